#!/bin/sh
# The layers' include rule (README, "Architecture"): what sits below may not include what sits
# above it. Lists every offending #include as FILE:LINE and exits 1 when there is one.
#   pipeline/core, pipeline/gpu, pipeline/engine, formats   may not include stages/,
#                                                            pipeline/turntable/ or pipeline/cli/
#   stages                                                   may not include pipeline/turntable/
#                                                            or pipeline/cli/
#   check_layers.sh SOURCE_DIR
set -u
root=${1:?usage: check_layers.sh SOURCE_DIR}
status=0
check() {  # check "DIRS" "FORBIDDEN-PREFIX-REGEX"
    dirs=$1
    forbidden=$2
    for d in $dirs; do
        [ -d "$root/$d" ] || continue
        hits=$(cd "$root" && grep -rnE "^[[:space:]]*#[[:space:]]*include[[:space:]]*[<\"]($forbidden)/" \
            --include='*.h' --include='*.hpp' --include='*.cpp' --include='*.cc' --include='*.c' \
            --include='*.inl' --include='*.glsl' "$d")
        if [ -n "$hits" ]; then
            echo "$hits" | while IFS= read -r h; do echo "layering: $d may not include ($forbidden)/: $h"; done
            status=1
        fi
    done
}
check "pipeline/core pipeline/gpu pipeline/engine formats" "stages|pipeline/turntable|pipeline/cli"
check "stages" "pipeline/turntable|pipeline/cli"
[ $status -eq 0 ] && echo "layering: every include points down"
exit $status
