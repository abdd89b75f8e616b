#!/bin/sh
# Benchmark of incremental runs (measures; asserts nothing): 50 generated sphere scenes sharing
# two environments. Prints the cold run, the no-op rerun (goal: < 1 s and < 5 % of cold) and the
# rerun after one HDR changes (goal: one bake plus only that environment's 25 renders).
#   pipeline_bench.sh HELIOGRAPH [SCENES] [FLAGS...]
set -eu
heliograph=$1
n=${2:-50}
shift 2 2>/dev/null || shift $#
flags=${*:-"--frames 4 --size 64x64 --cube-size 32 --jobs 2"}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 - "$tmp/assets" "$n" <<'PY'
import math, os, sys
d, n = sys.argv[1], int(sys.argv[2])
os.makedirs(d, exist_ok=True)
def hdr(path, bright):
    w, h = 64, 32
    out = bytearray(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n" % (h, w))
    for y in range(h):
        for x in range(w):
            v = 0.1 + 0.4 * (h - y) / h + (bright if (x // 8, y // 8) == (2, 1) else 0.0)
            m, e = math.frexp(v)
            c = int(m * 256)
            out += bytes([c, c, c, e + 128])
    open(path, "wb").write(out)
hdr(os.path.join(d, "env_a.hdr"), 20.0)
hdr(os.path.join(d, "env_b.hdr"), 8.0)
for i in range(n):
    env = "env_a.hdr" if i % 2 == 0 else "env_b.hdr"
    metal, rough = (i % 5) / 4, ((i // 5) % 5) / 4
    open(os.path.join(d, "scene_%02d.usda" % i), "w").write(f'''#usda 1.0
(
    defaultPrim = "World"
)
def Xform "World"
{{
    def Material "M"
    {{
        token outputs:surface.connect = </World/M/S.outputs:surface>
        def Shader "S"
        {{
            uniform token info:id = "UsdPreviewSurface"
            color3f inputs:diffuseColor = (0.8, 0.3, 0.1)
            float inputs:metallic = {metal}
            float inputs:roughness = {rough}
            token outputs:surface
        }}
    }}
    def Sphere "Ball" (
        prepend apiSchemas = ["MaterialBindingAPI"]
    )
    {{
        rel material:binding = </World/M>
    }}
    def DomeLight "Dome"
    {{
        asset inputs:texture:file = @./{env}@
    }}
}}
''')
PY
run() {
  start=$(date +%s.%N)
  "$heliograph" run "$tmp/assets" --out "$tmp/out" --cache "$tmp/cache" $flags --json > "$tmp/$1.json" 2>/dev/null
  end=$(date +%s.%N)
  echo "$end - $start" | bc
}
cold=$(run cold)
noop=$(run noop)
python3 - "$tmp/assets/env_a.hdr" <<'PY'
import sys
b = bytearray(open(sys.argv[1], "rb").read()); b[-5] ^= 0x10; open(sys.argv[1], "wb").write(b)
PY
hdr=$(run hdr)
python3 - "$tmp" "$n" "$cold" "$noop" "$hdr" "$flags" <<'PY'
import json, sys, collections
tmp, n, cold, noop, hdr, flags = sys.argv[1], sys.argv[2], *map(float, sys.argv[3:6]), sys.argv[6]
def ran(name):
    r = json.load(open(f"{tmp}/{name}.json"))
    c = collections.Counter(s["stage"] for s in r["stages"] if s["status"] == "ran")
    return r, dict(c)
print(f"{n} scenes, 2 environments, flags: {flags}")
for name, t in (("cold", cold), ("noop", noop), ("hdr", hdr)):
    r, c = ran(name)
    print(f"  {name:<5} {t:7.3f} s  (in-process {r['wall_seconds']:.3f} s)  device created: {r['gpu_device_created']}  ran: {c}")
print(f"  no-op / cold = {100 * noop / cold:.2f} %")
PY
