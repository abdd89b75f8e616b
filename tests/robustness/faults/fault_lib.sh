# Shared by the fault tests (sourced): a small turntable run of examples/showroom and the checks
# every fault must pass afterwards. Expects $heliograph, $src and $tmp.
flags="--size 32x32 --cube-size 16 --frames 2"

run_showroom() {  # run_showroom OUT CACHE [extra args...]
  local out=$1 cache=$2
  shift 2
  "$heliograph" run "$src/examples/showroom" --out "$out" --cache "$cache" $flags "$@"
}

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# The published files of OUT (frames, contact sheets, USD layers, videos) equal those of REFERENCE
# byte for byte, and OUT holds nothing else: no staging folder, no partial scene. report.json and
# index.html carry timings and are only required to exist.
same_outputs() {  # same_outputs OUT REFERENCE WHAT
  local out=$1 ref=$2 what=$3 f
  local listed
  listed=$(diff <(cd "$ref" && find . -type f | sort) <(cd "$out" && find . -type f | sort) | head -5 | tr '\n' ' ' || true)
  [[ -z $listed ]] || fail "$what: the files in $out differ from a clean run's: $listed"
  while read -r f; do
    cmp -s "$ref/$f" "$out/$f" || fail "$what: $f differs from a clean run's"
  done < <(cd "$ref" && find . -type f ! -name report.json ! -name index.html ! -name publish.json \
                              ! -name environment.json | sort)
}

# CACHE verifies, and no writer's leftovers remain in it (after a run that cleaned up).
cache_clean() {  # cache_clean CACHE WHAT
  local cache=$1 what=$2
  "$heliograph" cache verify --cache "$cache" >"$tmp/verify.log" 2>&1 || fail "$what: cache verify: $(tail -3 "$tmp/verify.log")"
  [[ -z $(ls -A "$cache/tmp" 2>/dev/null) ]] || fail "$what: $cache/tmp is not empty: $(ls -A "$cache/tmp" | head -3)"
}
