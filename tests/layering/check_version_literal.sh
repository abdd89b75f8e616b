#!/bin/sh
# No source spells the project's version: it comes from CMake's PROJECT_VERSION through
# pipeline/core/version.h, so a release changes one line. Lists each literal as FILE:LINE.
#   check_version_literal.sh SOURCE_DIR VERSION
set -u
root=$1
version=$2
pattern=$(printf '%s' "\"$version\"" | sed 's/\./\\./g')
hits=$(cd "$root" && grep -rnE "$pattern" --include='*.h' --include='*.cpp' --include='*.glsl' pipeline stages formats shaders)
if [ -n "$hits" ]; then
    echo "$hits" | while IFS= read -r h; do echo "version literal (use heliograph::kVersion): $h"; done
    exit 1
fi
echo "no source spells \"$version\""
