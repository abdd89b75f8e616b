#!/usr/bin/env python3
"""The Slurm test's asset directory: the showroom's four scenes lit by two HDRs (studio.hdr through
their DomeLight, dusk.hdr as the directory default written here), plus one scene whose DomeLight
names a corrupt HDR: the planner cannot see it (the file exists), the bake refuses it, and one
chrome sphere under dusk.hdr: every material fully metallic, so its bake alone would leave out the
irradiance pass that the other dusk.hdr scenes read: a task must plan a bake as the whole
directory's run does, or the publish job finds other keys than the tasks built.
   make_farm_assets.py SHOWROOM DEST"""
import json, math, os, shutil, struct, sys

src, dest = sys.argv[1], sys.argv[2]
shutil.copytree(src, dest)

# dusk.hdr: a 64x32 Radiance file, flat (uncompressed) RGBE scanlines, a warm horizon under a
# dark-blue sky over a brown ground, so its bake differs from studio.hdr's.
w, h = 64, 32
def rgbe(r, g, b):
    v = max(r, g, b)
    if v < 1e-32:
        return bytes(4)
    m, e = math.frexp(v)
    s = m * 256.0 / v
    return bytes([int(r * s), int(g * s), int(b * s), e + 128])
rows = []
for y in range(h):
    t = (y + 0.5) / h  # 0 top, 1 bottom
    for x in range(w):
        if t < 0.5:
            k = t / 0.5
            rows.append(rgbe(0.05 + 1.9 * k ** 4, 0.08 + 0.9 * k ** 4, 0.3 + 0.2 * k))
        else:
            rows.append(rgbe(0.12, 0.08, 0.05))
with open(os.path.join(dest, "dusk.hdr"), "wb") as f:
    f.write(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n" % (h, w))
    f.write(b"".join(rows))

config = json.load(open(os.path.join(dest, "heliograph.json")))
config["environment"] = {"file": "dusk.hdr"}
json.dump(config, open(os.path.join(dest, "heliograph.json"), "w"), indent=2)

with open(os.path.join(dest, "chrome.usda"), "w") as f:
    f.write('''#usda 1.0
(
    defaultPrim = "World"
    upAxis = "Y"
)

def Xform "World"
{
    def Material "Chrome"
    {
        token outputs:surface.connect = </World/Chrome/Surface.outputs:surface>
        def Shader "Surface"
        {
            uniform token info:id = "UsdPreviewSurface"
            color3f inputs:diffuseColor = (0.95, 0.95, 0.95)
            float inputs:metallic = 1
            float inputs:roughness = 0.2
            token outputs:surface
        }
    }
    def Sphere "Ball" (
        prepend apiSchemas = ["MaterialBindingAPI"]
    )
    {
        double radius = 1
        rel material:binding = </World/Chrome>
    }
}
''')

# broken_light.usda: a sphere under a DomeLight whose HDR is not one.
with open(os.path.join(dest, "broken.hdr"), "wb") as f:
    f.write(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 32 +X 64\n" + b"\x02\x02\x00")
with open(os.path.join(dest, "broken_light.usda"), "w") as f:
    f.write('''#usda 1.0
(
    defaultPrim = "World"
    upAxis = "Y"
)

def Xform "World"
{
    def DomeLight "Sky"
    {
        asset inputs:texture:file = @./broken.hdr@
    }
    def Sphere "Ball"
    {
        double radius = 1
    }
}
''')
