#!/bin/sh
# The layering check can fail: a copy of the rule's directories with one forbidden include added
# in each lower layer must be refused, naming the file; the same tree without them passes.
#   check_layers_selftest.sh CHECK_SCRIPT
set -eu
check=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/pipeline/engine" "$tmp/formats/usd" "$tmp/stages/bake" "$tmp/pipeline/cli"
printf '#include "pipeline/core/error.h"\n' > "$tmp/pipeline/engine/ok.cpp"
printf '#include "formats/scene.h"\n' > "$tmp/stages/bake/ok.cpp"
"$check" "$tmp" >/dev/null || { echo "selftest: a clean tree was refused"; exit 1; }
for bad in "pipeline/engine/x.h:#include \"stages/render/turntable.h\"" \
           "formats/usd/y.cpp:#  include <pipeline/cli/commands.h>" \
           "pipeline/engine/z.cpp:#include \"pipeline/turntable/turntable_run.h\"" \
           "stages/bake/w.cpp:#include \"pipeline/cli/commands.h\""; do
    file=${bad%%:*}
    line=${bad#*:}
    printf '%s\n' "$line" > "$tmp/$file"
    if out=$("$check" "$tmp"); then echo "selftest: $file was not refused"; exit 1; fi
    echo "$out" | grep -q "$file:1:" || { echo "selftest: the refusal does not name $file: $out"; exit 1; }
    rm "$tmp/$file"
done
echo "selftest: every forbidden include was refused"
