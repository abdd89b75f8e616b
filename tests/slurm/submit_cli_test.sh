#!/usr/bin/env bash
# `heliograph submit` without a cluster: --dry-run writes documented scripts that bash parses
# (one bake task per distinct environment, one scene task per K scenes, the dependencies) and
# submits nothing; usage mistakes exit 2 with one line naming the option.
#   submit_cli_test.sh HELIOGRAPH SOURCE_DIR
set -eu
heliograph=$1 src=$2
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
"$here/make_farm_assets.py" "$src/examples/showroom" "$tmp/assets"
flags="--size 32x32 --frames 2 --cube-size 16"

"$heliograph" submit "$tmp/assets" --slurm --out "$tmp/out" --cache "$tmp/c" $flags \
    --chunk 2 --array-max 3 --partition render --dry-run > "$tmp/dry.txt"
folder=$(ls -d "$tmp/c/submissions"/*)
grep -q "^wrote $folder: 6 scenes: 6 to render in 3 task(s) of up to 2" "$tmp/dry.txt" || fail "$(cat "$tmp/dry.txt")"
for s in bake scenes publish; do
    bash -n "$folder/$s.sbatch" || fail "$s.sbatch does not parse"
    grep -q "^#SBATCH --partition=render$" "$folder/$s.sbatch" || fail "$s.sbatch: no partition"
    grep -q "^# " "$folder/$s.sbatch" || fail "$s.sbatch has no comments"
done
grep -q "^#SBATCH --array=0-2%3$" "$folder/scenes.sbatch" || fail "scenes array: $(grep array "$folder/scenes.sbatch")"
grep -q "^#SBATCH --array=0-2%3$" "$folder/bake.sbatch" || fail "bake array: $(grep array "$folder/bake.sbatch")"
[ "$(cat "$folder/tasks.txt")" = $'beacon,broken_light\nchrome,creased_cube\nseed_spheres,spheres' ] || fail "tasks: $(cat "$folder/tasks.txt")"
[ "$(wc -l < "$folder/bakes.txt")" = 3 ] || fail "bakes: $(cat "$folder/bakes.txt")"
grep -q -- "--size 32x32 --frames 2 --cube-size 16\|--frames 2 --size 32x32 --cube-size 16" "$folder/scenes.sbatch" ||
    fail "run flags not forwarded: $(grep run "$folder/scenes.sbatch")"
python3 -c 'import json,sys; m=json.load(open(sys.argv[1])); assert m["jobs"] == {}, m' "$folder/submission.json"
[ ! -e "$tmp/out" ] || fail "--dry-run wrote OUT"

expect2() {  # expect2 WHAT ARGS...: exit 2, one line on stderr naming WHAT
    local status=0
    "$heliograph" "${@:2}" > /dev/null 2> "$tmp/err" || status=$?
    [ $status = 2 ] || fail "$* exits $status, not 2"
    [ "$(wc -l < "$tmp/err")" = 1 ] || fail "$*: not one line: $(cat "$tmp/err")"
    grep -q -- "$1" "$tmp/err" || fail "$*: does not name $1: $(cat "$tmp/err")"
}
expect2 --slurm submit "$tmp/assets" --out "$tmp/o" --cache "$tmp/c" --dry-run
expect2 --out submit "$tmp/assets" --slurm --cache "$tmp/c" --dry-run
expect2 --cache submit "$tmp/assets" --slurm --out "$tmp/o" --dry-run
expect2 --chunk submit "$tmp/assets" --slurm --out "$tmp/o" --cache "$tmp/c" --chunk 0 --dry-run
expect2 --bakes-only submit "$tmp/assets" --slurm --out "$tmp/o" --cache "$tmp/c" --bakes-only --dry-run
expect2 "no scene 'nope'" submit "$tmp/assets" --slurm --out "$tmp/o" --cache "$tmp/c" --only nope --dry-run
expect2 "12345" submit --status 12345 --cache "$tmp/c"
status=0
PATH=/nonexistent "$heliograph" submit "$tmp/assets" --slurm --out "$tmp/o" --cache "$tmp/c" 2> "$tmp/err" || status=$?
[ $status = 2 ] && grep -q "sbatch is not on PATH" "$tmp/err" || fail "without sbatch: exit $status, $(cat "$tmp/err")"
echo ok
