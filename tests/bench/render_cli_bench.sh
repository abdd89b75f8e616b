#!/bin/sh
# The issue-4 render benchmark through the real CLI (measures; asserts nothing): a 96 x 48 quad
# Catmull-Clark torus cage (4608 quads; --complexity veryhigh = level 3 = 589,824 triangles),
# gold, under the procedural sky, 36 frames at 1024^2 with 4x MSAA, PNGs and contact sheet
# written. Prints wall seconds and peak RSS of each run (start-up, bake, refinement included;
# the BRDF LUT too, since each run starts from an empty cache).
#   render_cli_bench.sh HELIOGRAPH [RUNS] [EXTRA FLAGS...]
set -eu
heliograph=$1
runs=${2:-3}
shift 2 2>/dev/null || shift $#
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 - "$tmp/torus.usda" <<'PY'
import math, sys
around, tube, major, minor = 96, 48, 1.0, 0.35
pts, counts, idx = [], [], []
for i in range(around):
    a = 2 * math.pi * i / around
    for j in range(tube):
        b = 2 * math.pi * j / tube
        r = major + minor * math.cos(b)
        pts.append((r * math.cos(a), minor * math.sin(b), -r * math.sin(a)))
for i in range(around):
    for j in range(tube):
        i1, j1 = (i + 1) % around, (j + 1) % tube
        counts.append(4)
        idx += [i * tube + j, i1 * tube + j, i1 * tube + j1, i * tube + j1]
f = open(sys.argv[1], "w")
f.write('#usda 1.0\n(\n    defaultPrim = "World"\n    upAxis = "Y"\n)\n\ndef Xform "World"\n{\n')
f.write('    def Mesh "Torus" (\n        prepend apiSchemas = ["MaterialBindingAPI"]\n    )\n    {\n')
f.write('        uniform token subdivisionScheme = "catmullClark"\n')
f.write('        int[] faceVertexCounts = [%s]\n' % ", ".join(map(str, counts)))
f.write('        int[] faceVertexIndices = [%s]\n' % ", ".join(map(str, idx)))
f.write('        point3f[] points = [%s]\n' % ", ".join("(%.6f, %.6f, %.6f)" % p for p in pts))
f.write('        rel material:binding = </World/Gold>\n    }\n')
f.write('    def Material "Gold"\n    {\n        token outputs:surface.connect = </World/Gold/PBR.outputs:surface>\n')
f.write('        def Shader "PBR"\n        {\n            uniform token info:id = "UsdPreviewSurface"\n')
f.write('            color3f inputs:diffuseColor = (1, 0.766, 0.336)\n            float inputs:metallic = 1\n')
f.write('            float inputs:roughness = 0.3\n            token outputs:surface\n        }\n    }\n}\n')
PY
# Each run gets an empty cache of its own: `render` keeps what it makes (the import, the bake,
# the frames) in the artifact cache, and a second run of the same command would only copy.
for r in $(seq "$runs"); do
    rm -rf "$tmp/out" "$tmp/cache"
    /usr/bin/time -f "run $r: %e s wall, %M KB peak RSS" "$heliograph" render "$tmp/torus.usda" --frames 36 \
        --size 1024x1024 --msaa 4 --complexity veryhigh --sky "sun=35,120" -o "$tmp/out" --cache "$tmp/cache" \
        "$@" >/dev/null
done
ls "$tmp/out" | head -3
