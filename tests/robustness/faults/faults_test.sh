#!/usr/bin/env bash
# `heliograph run` under the faults a farm or a workstation meets (issue 21 item 4), each checked
# for a clear message, nothing half-written in OUT or the cache, and a clean recovery:
#   1. the disk fills during cache writes and publish (RLIMIT_FSIZE, SIGXFSZ ignored so write()
#      fails with EFBIG as on a full disk), at several sizes;
#   2. a read-only cache directory (a read-only bind mount in a private mount namespace, since the
#      tests may run as root, whom chmod does not stop; skipped where unshare is not allowed);
#   3. two runs writing the same OUT at once.
#   faults_test.sh HELIOGRAPH SOURCE_DIR
set -euo pipefail
heliograph=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/fault_lib.sh"

run_showroom "$tmp/clean" "$tmp/warm" >/dev/null 2>&1 || fail "the clean run failed"

# An OUT after a failed run holds, per scene, either the clean run's folder or nothing of it.
no_partial_scene() {  # no_partial_scene OUT WHAT
  local out=$1 what=$2 scene
  [[ -d $out ]] || return 0
  for scene in "$out"/*/; do
    [[ -d $scene ]] || continue
    [[ -d $tmp/clean/$(basename "$scene") ]] || fail "$what: $out holds $(basename "$scene"), which a clean run does not write"
    same_outputs "$scene" "$tmp/clean/$(basename "$scene")" "$what ($(basename "$scene"))"
  done
}

# A run that fails must say why in a line and exit with a status, not die of a signal.
failed_cleanly() {  # failed_cleanly STATUS LOG WHAT
  local status=$1 log=$2 what=$3
  ((status != 0 && status < 128)) || fail "$what: exit status $status (want a failure, not a signal): $(tail -3 "$log")"
  [[ -s $log ]] || fail "$what: failed without a message"
}

# 1. Disk full.
for kib in 64 512 4096; do
  what="disk full at $kib KiB"
  rm -rf "$tmp/out" "$tmp/cache"
  status=0
  (trap '' XFSZ; ulimit -f "$kib"; run_showroom "$tmp/out" "$tmp/cache") >"$tmp/full.log" 2>&1 || status=$?
  echo "$what: exit $status: $(tail -1 "$tmp/full.log")"
  ((status == 0)) || failed_cleanly "$status" "$tmp/full.log" "$what"
  grep -q "cannot write .*: File too large" "$tmp/full.log" || ((status == 0)) ||
    fail "$what: the message does not say the write failed: $(tail -3 "$tmp/full.log")"
  [[ -d $tmp/cache/objects ]] && cache_clean "$tmp/cache" "$what"
  no_partial_scene "$tmp/out" "$what"
  run_showroom "$tmp/out" "$tmp/cache" >"$tmp/run.log" 2>&1 || fail "$what: the next run failed: $(tail -3 "$tmp/run.log")"
  cache_clean "$tmp/cache" "$what"
  same_outputs "$tmp/out" "$tmp/clean" "$what"
done

# 2. A read-only cache: a warm one serves the run (shared locks need no write access); an empty
# one is refused with a message.
if unshare -m true 2>/dev/null; then
  read_only_run() {  # read_only_run CACHE OUT LOG: the run with CACHE mounted read-only
    local cache=$1 out=$2 log=$3
    unshare -m bash -c 'mount --bind -o ro "$1" "$1" && shift && exec "$@"' _ "$cache" \
      "$heliograph" run "$src/examples/showroom" --out "$out" --cache "$cache" $flags >"$log" 2>&1
  }
  what="read-only warm cache"
  rm -rf "$tmp/out"
  status=0
  read_only_run "$tmp/warm" "$tmp/out" "$tmp/ro.log" || status=$?
  echo "$what: exit $status: $(tail -1 "$tmp/ro.log")"
  ((status == 0)) || fail "$what: the run failed: $(grep -m1 -i error "$tmp/ro.log")"
  same_outputs "$tmp/out" "$tmp/clean" "$what"
  cache_clean "$tmp/warm" "$what"
  what="read-only empty cache"
  rm -rf "$tmp/out" "$tmp/empty" && mkdir -p "$tmp/empty"
  status=0
  read_only_run "$tmp/empty" "$tmp/out" "$tmp/ro.log" || status=$?
  echo "$what: exit $status: $(tail -1 "$tmp/ro.log")"
  failed_cleanly "$status" "$tmp/ro.log" "$what"
  grep -q -i "read-only" "$tmp/ro.log" || fail "$what: the message does not name the cause: $(tail -3 "$tmp/ro.log")"
  no_partial_scene "$tmp/out" "$what"
else
  echo "skipped: read-only cache (unshare -m is not allowed here)"
fi

# 3. Two runs writing the same OUT at once (one cache): both finish or one refuses clearly; OUT
# ends as a clean run's, the cache verifies.
what="two runs on one OUT"
rm -rf "$tmp/out" "$tmp/cache"
"$heliograph" run "$src/examples/showroom" --out "$tmp/out" --cache "$tmp/cache" $flags >"$tmp/a.log" 2>&1 &
a=$!
"$heliograph" run "$src/examples/showroom" --out "$tmp/out" --cache "$tmp/cache" $flags >"$tmp/b.log" 2>&1 &
b=$!
sa=0 sb=0
wait $a || sa=$?
wait $b || sb=$?
echo "$what: exits $sa and $sb: $(tail -1 "$tmp/a.log") / $(tail -1 "$tmp/b.log")"
((sa == 0)) || failed_cleanly "$sa" "$tmp/a.log" "$what (first)"
((sb == 0)) || failed_cleanly "$sb" "$tmp/b.log" "$what (second)"
((sa == 0 || sb == 0)) || fail "$what: neither run finished: $(tail -2 "$tmp/a.log") / $(tail -2 "$tmp/b.log")"
cache_clean "$tmp/cache" "$what"
same_outputs "$tmp/out" "$tmp/clean" "$what"
echo "ok: disk full, read-only cache and two runs on one OUT each failed cleanly or finished"
