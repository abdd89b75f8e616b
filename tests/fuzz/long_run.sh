#!/usr/bin/env bash
# The long fuzz run: each target for MINUTES (default 10) from the committed corpus and the seeds,
# then the corpus is merged (-merge=1: only inputs that add coverage are kept) back into
# tests/fuzz/corpus/<target>/. Inputs are capped at 4 KiB (ktx2_roundtrip: its own cap) so the
# committed corpus stays small, and files identical to a seed are left out (seeds from
# ../shared are third-party assets; they are read, never committed). Every crash input is copied
# to tests/fuzz/regressions/<target>/, which ctest replays (heliograph_fuzz_regression_tests):
# fix the bug, then commit both. Prints a Markdown table of executions and coverage per target
# for README ("Robustness") and writes it to the work directory.
#
# usage: tests/fuzz/long_run.sh [MINUTES (10)] [TARGET...]
#   env: as run_fuzzers.sh (HELIOGRAPH_FUZZ_WORK default build-fuzz/fuzz-long)
set -uo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
work=${HELIOGRAPH_FUZZ_WORK:-$root/build-fuzz/fuzz-long}
source "$root/tests/fuzz/fuzz_common.sh"
minutes=${1:-10}
shift || true
targets=("$@")
((${#targets[@]})) || targets=("${all_targets[@]}")
for t in "${!maxlen[@]}"; do ((maxlen[$t] > 4096)) && maxlen[$t]=4096; done

fuzz_build || exit 2
fuzz_seed "${targets[@]}" || exit 2
status=0
table=("| target | minutes | executions | exec/s | coverage (edges) | features | corpus files | corpus KiB | crashes |"
       "|---|---|---|---|---|---|---|---|---|")
for t in "${targets[@]}"; do
  committed=$root/tests/fuzz/corpus/$t
  rm -rf "$work/$t/corpus" "$work/$t/merged" "$work/$t/artifacts"
  mkdir -p "$work/$t/corpus" "$work/$t/merged" "$committed"
  cp -r "$committed/." "$work/$t/corpus/"
  echo "== fuzz_$t for ${minutes} min (corpus $(ls "$work/$t/corpus" | wc -l), seeds $(ls "$work/$t/seeds" | wc -l))"
  fuzz_run "$t" $((minutes * 60)) "$work/$t/corpus"
  rc=$?
  read -r execs rate cov ft <<<"$(fuzz_stats "$t")"
  crashes=0
  for a in "$work/$t/artifacts"/*; do
    [[ -f $a ]] || continue
    mkdir -p "$root/tests/fuzz/regressions/$t"
    cp "$a" "$root/tests/fuzz/regressions/$t/"
    crashes=$((crashes + 1))
    echo "   crash input -> tests/fuzz/regressions/$t/$(basename "$a")"
  done
  ((rc != 0)) && { status=1; fuzz_crash_summary "$t"; }
  # Merge what survived into a fresh minimal corpus, then drop copies of seeds. Edges only
  # (-use_counters=0), not hit counts: that keeps every edge with about half the files
  # (fuzz_usda, 2 minutes: 469 files / 1.9 MiB with counters, 268 / 1.1 MiB without).
  "$build/tests/fuzz/fuzz_$t" -merge=1 -use_counters=0 -max_len="${maxlen[$t]}" -timeout=10 -rss_limit_mb=2560 \
    "$work/$t/merged" "$work/$t/corpus" >"$work/$t/merge.log" 2>&1 || { status=1; echo "   merge failed: $work/$t/merge.log"; }
  for s in "$work/$t/seeds"/*; do
    [[ -f $s ]] && rm -f "$work/$t/merged/$(sha1sum "$s" | cut -d' ' -f1)"
  done
  if [[ -n $(ls "$work/$t/merged") || ! -n $(ls "$committed") ]]; then
    rm -rf "$committed" && cp -r "$work/$t/merged" "$committed"
  fi
  files=$(ls "$committed" | wc -l)
  kib=$(du -sk "$committed" | cut -f1)
  table+=("| $t | $minutes | $execs | $rate | $cov | $ft | $files | $kib | $crashes |")
done
printf '%s\n' "${table[@]}" | tee "$work/long_run.md"
exit $status
