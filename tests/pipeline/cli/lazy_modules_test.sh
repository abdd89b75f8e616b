#!/bin/sh
# Commands that read and write no image, video or managed colour load none of OpenImageIO,
# FFmpeg or OpenColorIO (they live in modules loaded on first use, pipeline/core/module_loader.h):
# the binary's own libraries are listed by the dynamic loader (LD_DEBUG=files), and libvulkan,
# which the binary links, must be among them, so an empty or unparsed listing fails too.
#   lazy_modules_test.sh HELIOGRAPH SOURCE_DIR
set -eu
heliograph=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
check() {
    LD_DEBUG=files "$@" >/dev/null 2>"$tmp/libs" || { echo "FAIL: $* exited $?"; cat "$tmp/libs" | tail -5; exit 1; }
    grep -q 'file=libvulkan' "$tmp/libs" || { echo "FAIL: no library listing for $*"; exit 1; }
    for lib in libOpenImageIO libavcodec libOpenColorIO libheliograph_image libheliograph_video libheliograph_colour; do
        if grep -q "file=[^ ]*$lib" "$tmp/libs"; then echo "FAIL: $* loads $lib"; exit 1; fi
    done
    echo "ok: $*"
}
check "$heliograph" --version
check "$heliograph" --help
check "$heliograph" plan "$src/examples/showroom" -o "$tmp/out" --cache "$tmp/cache"
