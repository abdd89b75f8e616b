#!/usr/bin/env bash
# kill -9 of `heliograph run` at seeded random moments. Each kill starts from an empty cache and
# output folder (so there is work to interrupt) and lands at a delay drawn uniformly from the
# length of a clean run (a run that finished first, the machine being faster than when the clean
# run was timed, does not count: delays are drawn until KILLS runs were killed, at most 3 × KILLS
# tries); it is followed by `cache verify` (nothing corrupt, even before any
# recovery), a run that completes, `cache verify` again (no temp left) and a byte comparison
# with the clean run's outputs. The delays come from Python's random.Random(SEED), so a failure
# names its seed and delay and replays exactly.
#   kill_at_random_test.sh HELIOGRAPH SOURCE_DIR [KILLS (8)] [SEED (21)]
# ctest runs 8 kills (robustness.kill_at_random); the long mode (README, "Robustness") is
#   tests/robustness/faults/kill_at_random_test.sh build/heliograph . 50
set -euo pipefail
heliograph=$1 src=$2 kills=${3:-8} seed=${4:-21}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/fault_lib.sh"

start=$(date +%s.%N)
run_showroom "$tmp/clean" "$tmp/clean-cache" >/dev/null 2>&1 || fail "the clean run failed"
clean_seconds=$(python3 -c "print('%.2f' % ($(date +%s.%N) - $start))")
mapfile -t delays < <(python3 -c "
import random
r = random.Random($seed)
for _ in range(3 * $kills): print('%.3f' % r.uniform(0.02, 0.98 * $clean_seconds))")

killed=0 tries=0
for d in "${delays[@]}"; do
  ((killed < kills)) || break
  tries=$((tries + 1))
  what="try $tries, kill $((killed + 1))/$kills (seed $seed, at ${d}s of a ${clean_seconds}s run)"
  rm -rf "$tmp/out" "$tmp/cache"
  # The binary itself in the background (not a function: $! would be a subshell, and the kill
  # would leave the run going).
  "$heliograph" run "$src/examples/showroom" --out "$tmp/out" --cache "$tmp/cache" $flags >/dev/null 2>&1 &
  pid=$!
  sleep "$d"
  kill -9 "$pid" 2>/dev/null || true
  # Killed only if it died of the signal (a run that had finished is a zombie kill still hits).
  status=0
  wait "$pid" 2>/dev/null || status=$?
  ((status == 128 + 9)) && killed=$((killed + 1))
  # A run killed before it made the cache leaves nothing to verify (verify refuses a missing one).
  if [[ -d $tmp/cache/objects ]]; then
    "$heliograph" cache verify --cache "$tmp/cache" >"$tmp/verify.log" 2>&1 ||
      fail "$what: cache verify right after the kill: $(tail -3 "$tmp/verify.log")"
  fi
  run_showroom "$tmp/out" "$tmp/cache" >"$tmp/run.log" 2>&1 || fail "$what: the next run failed: $(tail -3 "$tmp/run.log")"
  cache_clean "$tmp/cache" "$what"
  same_outputs "$tmp/out" "$tmp/clean" "$what"
done
((killed == kills)) || fail "only $killed of $kills runs were killed mid-way in ${#delays[@]} tries"
echo "ok: $killed runs killed mid-way in $tries tries (clean run ${clean_seconds}s), every one recovered"
