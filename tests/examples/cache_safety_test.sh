#!/bin/sh
# Two heliograph processes on one cache build each key once. (kill -9 at random moments is
# tests/robustness/faults/kill_at_random_test.sh.)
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

echo ok
