#!/usr/bin/env bash
# Builds the fuzz preset (clang-14, libFuzzer, ASan + UBSan) and runs every fuzz target for a
# bounded time on a corpus seeded from tests/data, ../shared/assets, generated seeds and
# tests/fuzz/regressions. Prints executions per target; exits non-zero when any target crashed
# (the crashing input is kept under the work directory: copy it into regressions/<target>/).
#
# usage: tests/fuzz/run_fuzzers.sh [SECONDS_PER_TARGET (20)] [TARGET...]
#   targets: usda usdz usdc gltf latlong ktx2 mtlx (default: all)
#   env: HELIOGRAPH_FUZZ_WORK  work directory (default build-fuzz/fuzz-work; corpora grow there)
#        HELIOGRAPH_SHARED_DIR shared/ folder (default ../shared next to the repository)
#        HELIOGRAPH_FUZZ_NO_BUILD=1  skip the configure/build step
#        HELIOGRAPH_FUZZ_SEED=N  libFuzzer -seed (default: random)
set -uo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
seconds=${1:-20}
shift || true
targets=("$@")
((${#targets[@]})) || targets=(usda usdz usdc gltf latlong ktx2 mtlx)
build=$root/build-fuzz
work=${HELIOGRAPH_FUZZ_WORK:-$build/fuzz-work}
shared=${HELIOGRAPH_SHARED_DIR:-$root/../shared}

if [[ -z ${HELIOGRAPH_FUZZ_NO_BUILD:-} ]]; then
  cmake --preset fuzz >/dev/null || { echo "run_fuzzers: configure failed" >&2; exit 2; }
  cmake --build --preset fuzz || { echo "run_fuzzers: build failed" >&2; exit 2; }
fi

# Seeds: copies of small files only (the corpora are scratch; nothing big is committed).
seed() {  # seed TARGET MAXBYTES FILES...
  local t=$1 max=$2
  shift 2
  local f
  [[ -d $work/$t/seeds ]] || return 0
  for f in "$@"; do
    [[ -f $f ]] || continue
    (($(stat -c %s "$f") <= max)) || continue
    cp -f "$f" "$work/$t/seeds/$(echo "${f#"$root"/}" | tr '/' '_' | sed 's/^[._]*//')"
  done
}
rm -rf "$work/generated"
"$build/tests/fuzz/fuzz_make_seeds" "$work/generated" || { echo "run_fuzzers: seed generation failed" >&2; exit 2; }
for t in "${targets[@]}"; do
  rm -rf "$work/$t/seeds"
  mkdir -p "$work/$t/corpus" "$work/$t/seeds" "$work/$t/artifacts"
  seed "$t" 1000000 "$work/generated/$t"/* "$root/tests/fuzz/regressions/$t"/*
done
shopt -s globstar nullglob
seed usda 65536 "$root"/tests/data/**/*.usda "$shared"/assets/usd/**/*.usda "$root"/examples/**/*.usda
seed usdz 262144 "$shared"/assets/usd/**/*.usdz
seed usdc 65536 "$shared"/assets/usd/**/*.usdc "$shared"/assets/usd/crate/**/*.usd
seed gltf 65536 "$root"/tests/data/**/*.gltf "$shared"/assets/gltf/**/*.glb "$shared"/assets/gltf/**/*.gltf
seed latlong 262144 "$root"/tests/data/**/*.exr "$root"/tests/data/**/*.hdr
seed ktx2 262144 "$root"/tests/data/**/*.ktx2
seed mtlx 65536 "$root"/tests/data/**/*.mtlx "$shared"/assets/usd/**/*.mtlx
shopt -u globstar nullglob

declare -A maxlen=([usda]=65536 [usdz]=262144 [usdc]=65536 [gltf]=65536 [latlong]=262144 [ktx2]=65536 [mtlx]=65536)
declare -A dict=([usda]=usda.dict [gltf]=gltf.dict [mtlx]=mtlx.dict)
status=0
summary=()
for t in "${targets[@]}"; do
  bin=$build/tests/fuzz/fuzz_$t
  [[ -x $bin ]] || { echo "run_fuzzers: no $bin" >&2; status=2; continue; }
  log=$work/$t/fuzz.log
  args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2560 -max_len="${maxlen[$t]}"
        -print_final_stats=1 -artifact_prefix="$work/$t/artifacts/")
  # HELIOGRAPH_FUZZ_SEED fixes libFuzzer's random seed (CI sets it, so a red run can be replayed).
  [[ -n ${HELIOGRAPH_FUZZ_SEED:-} ]] && args+=(-seed="$HELIOGRAPH_FUZZ_SEED")
  [[ -n ${dict[$t]:-} ]] && args+=(-dict="$root/tests/fuzz/${dict[$t]}")
  echo "== fuzz_$t for ${seconds}s (seeds: $(ls "$work/$t/seeds" | wc -l), log: $log)"
  ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:abort_on_error=0} \
  UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
    "$bin" "${args[@]}" "$work/$t/corpus" "$work/$t/seeds" >"$log" 2>&1
  rc=$?
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | tail -1 | grep -o '[0-9]*$')
  execs=${execs:-?}
  crashes=$(ls "$work/$t/artifacts" | wc -l)
  if ((rc != 0)); then
    status=1
    echo "   CRASH (exit $rc): $(ls -t "$work/$t/artifacts" | head -1)"
    grep -m3 -E 'ERROR: (AddressSanitizer|libFuzzer|UndefinedBehaviorSanitizer)|runtime error|uncaught exception|SUMMARY' "$log" | sed 's/^/   /'
  fi
  summary+=("$(printf '%-8s %10s execs  %s artifacts  exit %s' "$t" "$execs" "$crashes" "$rc")")
done
echo "== summary (${seconds}s per target)"
printf '%s\n' "${summary[@]}"
exit $status
