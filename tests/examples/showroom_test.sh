#!/bin/sh
# The committed showroom is what make_showroom writes, and `heliograph run` renders all of it.
#   showroom_test.sh MAKE_SHOWROOM HELIOGRAPH SOURCE_DIR
set -eu
make_showroom=$1 heliograph=$2 src=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$make_showroom" "$tmp/gen"
for f in spheres.usda seed_spheres.usda lighting/studio_dome.usda creased_cube.usda cages/creased_cube_cage.usda beacon.gltf studio.hdr; do
  cmp "$tmp/gen/$f" "$src/examples/showroom/$f" || { echo "examples/showroom/$f is stale: rerun make_showroom"; exit 1; }
done
test "$(wc -c < "$src/examples/showroom/studio.hdr")" -lt 204800
# The whole showroom, small: every scene publishes; a second run runs nothing.
"$heliograph" run "$src/examples/showroom" --out "$tmp/out" --cache "$tmp/cache" --frames 2 --size 48x48 --json > "$tmp/r1.json"
grep -q '"scenes_failed": 0' "$tmp/r1.json"
"$heliograph" run "$src/examples/showroom" --out "$tmp/out" --cache "$tmp/cache" --frames 2 --size 48x48 --json > "$tmp/r2.json"
grep -q '"ran": 0' "$tmp/r2.json"
grep -q '"gpu_device_created": false' "$tmp/r2.json"
for s in spheres seed_spheres creased_cube beacon; do
  test -f "$tmp/out/$s/contact_sheet.png"
  grep -q 'xformOp:rotateY.timeSamples' "$tmp/out/$s/turntable.usda"
done
grep -q 'Subdivide' "$tmp/r1.json"
echo ok
