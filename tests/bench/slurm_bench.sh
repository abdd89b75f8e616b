#!/usr/bin/env bash
# Benchmark (measures; asserts nothing): the Slurm test's four scenes under two HDRs, a local
# `heliograph run` and `heliograph submit --slurm` (submission to the published report) on the
# project's single-node cluster, interleaved RUNS times, each from an empty cache. Prints every
# time and the median and range of each. Starts and stops its own cluster.
#   slurm_bench.sh HELIOGRAPH SOURCE_DIR [RUNS] [FLAGS...]
set -eu
heliograph=$(realpath "$1") src=$(realpath "$2") runs=${3:-5}
shift 3 2>/dev/null || shift $#
flags=${*:-"--size 32x32 --frames 2 --cube-size 16"}
here=$(cd "$(dirname "$0")/../slurm" && pwd)
tmp=$(mktemp -d)
cluster=$tmp/cluster
trap '"$here/cluster.sh" stop "$cluster" > /dev/null; rm -rf "$tmp"' EXIT
"$here/cluster.sh" start "$cluster" || exit $?
eval "$("$here/cluster.sh" env "$cluster")"
. "$here/jobs.sh"
"$here/make_farm_assets.py" "$src/examples/showroom" "$tmp/assets"
rm "$tmp/assets/broken_light.usda" "$tmp/assets/broken.hdr" "$tmp/assets/chrome.usda"
now() { date +%s.%N; }
local_times=() farm_times=()
for r in $(seq "$runs"); do
    rm -rf "$tmp/l" "$tmp/lc" "$tmp/f" "$tmp/fc"
    t=$(now)
    "$heliograph" run "$tmp/assets" --out "$tmp/l" --cache "$tmp/lc" $flags > /dev/null 2>&1
    local_times+=("$(echo "$(now) - $t" | bc)")
    t=$(now)
    "$heliograph" submit "$tmp/assets" --slurm --out "$tmp/f" --cache "$tmp/fc" $flags --json > "$tmp/sub.json"
    wait_jobs $(python3 -c 'import json,sys; print(" ".join(json.load(open(sys.argv[1]))["jobs"].values()))' "$tmp/sub.json")
    farm_times+=("$(echo "$(now) - $t" | bc)")
    [ -f "$tmp/f/report.json" ] || { echo "run $r: the farm published nothing"; exit 1; }
    echo "run $r: local ${local_times[-1]} s, slurm ${farm_times[-1]} s (load $(cut -d' ' -f1 /proc/loadavg))"
done
python3 - "${local_times[*]}" "${farm_times[*]}" <<'PY'
import statistics, sys
for name, arg in zip(("local run", "slurm submit"), sys.argv[1:]):
    t = sorted(float(x) for x in arg.split())
    print("%-13s median %.2f s (%.2f-%.2f), %d runs" % (name, statistics.median(t), t[0], t[-1], len(t)))
PY
