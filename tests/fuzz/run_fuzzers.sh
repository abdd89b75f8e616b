#!/usr/bin/env bash
# Builds the fuzz preset (clang-14, libFuzzer, ASan + UBSan) and runs every fuzz target for a
# bounded time, starting from the committed corpus (tests/fuzz/corpus/) and seeds from tests/data,
# ../shared/assets, generated seeds and tests/fuzz/regressions. Prints executions, executions a
# second and coverage per target; exits non-zero when any target crashed (the input is kept under
# the work directory: copy it into regressions/<target>/). The committed corpus is not changed
# (long_run.sh grows it).
#
# usage: tests/fuzz/run_fuzzers.sh [SECONDS_PER_TARGET (20)] [TARGET...]
#   targets: usda compose usdz usdc gltf latlong ktx2 ktx2_roundtrip mtlx (default: all)
#   env: HELIOGRAPH_FUZZ_WORK  work directory (default build-fuzz/fuzz-work)
#        HELIOGRAPH_SHARED_DIR shared/ folder (default ../shared next to the repository)
#        HELIOGRAPH_FUZZ_NO_BUILD=1  skip the configure/build step
#        HELIOGRAPH_FUZZ_SEED=N  libFuzzer -seed (default: random)
#        HELIOGRAPH_FUZZ_JOBS=N  targets run at once (default: nproc)
set -uo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
work=${HELIOGRAPH_FUZZ_WORK:-$root/build-fuzz/fuzz-work}
source "$root/tests/fuzz/fuzz_common.sh"
seconds=${1:-20}
shift || true
targets=("$@")
((${#targets[@]})) || targets=("${all_targets[@]}")

fuzz_build || exit 2
fuzz_seed "${targets[@]}" || exit 2
# Targets run side by side, HELIOGRAPH_FUZZ_JOBS at a time (default: one a core), each on its own
# scratch copy of the committed corpus: what this run finds stays in the work directory.
jobs_max=${HELIOGRAPH_FUZZ_JOBS:-$(nproc)}
fuzz_one() {
  local t=$1
  rm -rf "$work/$t/corpus" "$work/$t/artifacts" "$work/$t/rc"
  mkdir -p "$work/$t/corpus"
  [[ -d $root/tests/fuzz/corpus/$t ]] && cp -r "$root/tests/fuzz/corpus/$t/." "$work/$t/corpus/"
  echo "== fuzz_$t for ${seconds}s (corpus $(ls "$work/$t/corpus" | wc -l), seeds $(ls "$work/$t/seeds" | wc -l))"
  fuzz_run "$t" "$seconds" "$work/$t/corpus"
  echo $? >"$work/$t/rc"
}
for t in "${targets[@]}"; do
  while (($(jobs -rp | wc -l) >= jobs_max)); do wait -n; done
  fuzz_one "$t" &
done
wait
status=0
summary=()
for t in "${targets[@]}"; do
  rc=$(cat "$work/$t/rc" 2>/dev/null || echo 2)
  read -r execs rate cov ft <<<"$(fuzz_stats "$t")"
  if ((rc != 0)); then
    status=1
    echo "   fuzz_$t CRASH (exit $rc): $(ls -t "$work/$t/artifacts" | head -1)"
    fuzz_crash_summary "$t"
  fi
  summary+=("$(printf '%-15s %10s execs %8s/s  cov %6s  ft %6s  exit %s' "$t" "$execs" "$rate" "$cov" "$ft" "$rc")")
done
echo "== summary (${seconds}s per target)"
printf '%s\n' "${summary[@]}"
exit $status
