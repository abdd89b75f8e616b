#!/bin/sh
# Two heliograph processes on one cache build each key once; kill -9 at four moments leaves the
# cache consistent: the next run completes, `cache verify` passes and the outputs equal a clean
# run's.
#   cache_safety_test.sh HELIOGRAPH SOURCE_DIR
set -eu
heliograph=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
flags="--size 32x32 --cube-size 16"

# Concurrent: the same showroom into two output directories at once.
"$heliograph" run "$src/examples/showroom" --out "$tmp/o1" --cache "$tmp/c" $flags --frames 2 --json > "$tmp/a.json" 2>/dev/null &
pa=$!
"$heliograph" run "$src/examples/showroom" --out "$tmp/o2" --cache "$tmp/c" $flags --frames 2 --json > "$tmp/b.json" 2>/dev/null &
pb=$!
wait $pa
wait $pb
python3 - "$tmp/a.json" "$tmp/b.json" <<'PY'
import json, sys, collections
ran = collections.Counter()
for f in sys.argv[1:]:
    r = json.load(open(f))
    assert r["summary"]["scenes_failed"] == 0, r["scenes"]
    for s in r["stages"]:
        if s["status"] == "ran" and s["stage"] not in ("LightProbe", "Publish"):
            ran[s["key"]] += 1
dup = [k for k, n in ran.items() if n > 1]
assert not dup, "keys built twice: %s" % dup
PY
"$heliograph" cache verify --cache "$tmp/c"

# kill -9 in a loop, each time a little later; then a run completes and verify passes.
for delay in 0.3 0.7 1.1 1.6; do
  rm -rf "$tmp/o3"
  "$heliograph" run "$src/examples/showroom" --out "$tmp/o3" --cache "$tmp/k" $flags --frames 3 > /dev/null 2>&1 &
  p=$!
  sleep $delay
  kill -9 $p 2>/dev/null || true
  wait $p 2>/dev/null || true
  # A run killed before it made the cache leaves nothing to verify (cache refuses a missing one).
  [ ! -d "$tmp/k" ] || "$heliograph" cache verify --cache "$tmp/k" > /dev/null
done
"$heliograph" run "$src/examples/showroom" --out "$tmp/o3" --cache "$tmp/k" $flags --frames 3 > /dev/null 2>&1
"$heliograph" cache verify --cache "$tmp/k"
test -z "$(ls "$tmp/k/tmp")"

# What survived the kills equals a clean run's output, byte for byte (frames, contact sheets,
# USD layers; report.json and index.html carry timings and are not compared).
"$heliograph" run "$src/examples/showroom" --out "$tmp/clean" --cache "$tmp/fresh" $flags --frames 3 > /dev/null 2>&1
for scene in "$tmp/clean"/*/; do
  name=$(basename "$scene")
  for f in $(cd "$scene" && find . -type f \( -name '*.png' -o -name '*.usda' \) | sort); do
    cmp -s "$scene/$f" "$tmp/o3/$name/$f" || { echo "after kill -9: $name/$f differs from a clean run"; exit 1; }
  done
done
echo ok
