# Shared by run_fuzzers.sh (the short CI run) and long_run.sh (the long run that grows
# tests/fuzz/corpus/): the target list, the build, the seed corpora and one target's run.
# Sourced, not run; expects $root (the repository) and $work (the work directory).
all_targets=(usda compose usdz usdc gltf latlong ktx2 ktx2_roundtrip mtlx)
declare -A maxlen=([usda]=65536 [compose]=65536 [usdz]=262144 [usdc]=65536 [gltf]=65536 [latlong]=262144
                   [ktx2]=65536 [ktx2_roundtrip]=4096 [mtlx]=65536)
build=$root/build-fuzz
shared=${HELIOGRAPH_SHARED_DIR:-$root/../shared}

fuzz_build() {
  [[ -n ${HELIOGRAPH_FUZZ_NO_BUILD:-} ]] && return 0
  local launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  cmake --preset fuzz "${launcher[@]}" >/dev/null || { echo "fuzz: configure failed" >&2; return 2; }
  cmake --build --preset fuzz || { echo "fuzz: build failed" >&2; return 2; }
}

# The dictionary file for target $1 (empty when it has none); compose's adds its arcs to usda's.
fuzz_dict() {
  case $1 in
    usda) echo "$root/tests/fuzz/usda.dict" ;;
    gltf) echo "$root/tests/fuzz/gltf.dict" ;;
    mtlx) echo "$root/tests/fuzz/mtlx.dict" ;;
    compose) cat "$root/tests/fuzz/usda.dict" "$root/tests/fuzz/compose.dict" >"$work/compose.dict"
             echo "$work/compose.dict" ;;
  esac
}

# Fills $work/<target>/seeds for each target named: generated seeds, the regression inputs, the
# committed corpus' neighbours in tests/data, ../shared/assets and examples (small files only;
# the seeds are scratch, never committed).
fuzz_seed() {
  local t
  rm -rf "$work/generated"
  "$build/tests/fuzz/fuzz_make_seeds" "$work/generated" || { echo "fuzz: seed generation failed" >&2; return 2; }
  for t in "$@"; do
    rm -rf "$work/$t/seeds"
    mkdir -p "$work/$t/seeds" "$work/$t/artifacts"
    seed_files "$t" 1000000 "$work/generated/$t"/* "$root/tests/fuzz/regressions/$t"/*
  done
  shopt -s globstar nullglob
  seed_files usda 65536 "$root"/tests/data/**/*.usda "$shared"/assets/usd/**/*.usda "$root"/examples/**/*.usda
  # compose's input is layers joined by "@@@" lines: one layer alone is a root with no others.
  seed_files compose 16384 "$root"/tests/data/**/*.usda "$shared"/assets/usd/**/*.usda "$root"/examples/**/*.usda
  seed_files usdz 262144 "$shared"/assets/usd/**/*.usdz
  seed_files usdc 65536 "$shared"/assets/usd/**/*.usdc "$shared"/assets/usd/crate/**/*.usd
  seed_files gltf 65536 "$root"/tests/data/**/*.gltf "$shared"/assets/gltf/**/*.glb "$shared"/assets/gltf/**/*.gltf
  seed_files latlong 262144 "$root"/tests/data/**/*.exr "$root"/tests/data/**/*.hdr
  seed_files ktx2 262144 "$root"/tests/data/**/*.ktx2
  seed_files mtlx 65536 "$root"/tests/data/**/*.mtlx "$shared"/assets/usd/**/*.mtlx
  shopt -u globstar nullglob
}

seed_files() {  # seed_files TARGET MAXBYTES FILES...
  local t=$1 max=$2 f
  shift 2
  [[ -d $work/$t/seeds ]] || return 0
  for f in "$@"; do
    [[ -f $f ]] || continue
    (($(stat -c %s "$f") <= max)) || continue
    cp -f "$f" "$work/$t/seeds/$(echo "${f#"$root"/}" | tr '/' '_' | sed 's/^[._]*//')"
  done
}

# fuzz_run TARGET SECONDS CORPUS_DIR [extra libFuzzer flags...]: runs one target on CORPUS_DIR
# (new inputs go there) and its seeds; the log is $work/TARGET/fuzz.log. Returns libFuzzer's
# status. fuzz_stats then prints "execs exec/s cov ft corpus-size" from that log.
fuzz_run() {
  local t=$1 seconds=$2 corpus=$3
  shift 3
  local bin=$build/tests/fuzz/fuzz_$t dict
  [[ -x $bin ]] || { echo "fuzz: no $bin" >&2; return 2; }
  mkdir -p "$corpus" "$work/$t/artifacts"
  # -entropic=0: libFuzzer 14's entropic schedule searches its rare-feature list for every feature
  # of every execution; with our ~10k features that was 61% of fuzz_usda's time, for the same
  # coverage in equal time (measured: README, "Robustness").
  local args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2560 -max_len="${maxlen[$t]}" -entropic=0 -print_funcs=0
              -print_final_stats=1 -artifact_prefix="$work/$t/artifacts/" "$@")
  # HELIOGRAPH_FUZZ_SEED fixes libFuzzer's random seed (CI sets it, so a red run can be replayed).
  [[ -n ${HELIOGRAPH_FUZZ_SEED:-} ]] && args+=(-seed="$HELIOGRAPH_FUZZ_SEED")
  dict=$(fuzz_dict "$t")
  [[ -n $dict ]] && args+=(-dict="$dict")
  # Two frames of allocation stack and a 64 MiB quarantine (defaults 30 and 256 MiB): half the
  # cost of every malloc, and a crash still prints its whole stack (replay it without these).
  ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:abort_on_error=0:malloc_context_size=2:quarantine_size_mb=64} \
  UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
    "$bin" "${args[@]}" "$corpus" "$work/$t/seeds" >"$work/$t/fuzz.log" 2>&1
}

fuzz_stats() {
  local log=$work/$1/fuzz.log execs rate cov ft
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | tail -1 | grep -o '[0-9]*$')
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | tail -1 | grep -o '[0-9]*$')
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*$')
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*$')
  echo "${execs:-?} ${rate:-?} ${cov:-?} ${ft:-?}"
}

# Prints why target $1 crashed (its log's first sanitizer/libFuzzer lines).
fuzz_crash_summary() {
  grep -m3 -E 'ERROR: (AddressSanitizer|libFuzzer|UndefinedBehaviorSanitizer)|runtime error|uncaught exception|SUMMARY' \
    "$work/$1/fuzz.log" | sed 's/^/   /'
}
