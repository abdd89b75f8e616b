// Copies the environment's mip 0 into the prefiltered cube's mip 0 (roughness 0 is a mirror)
// and, when bright texels were extracted, writes the residual cube's mip 0 in the same sweep:
// the environment with the block under each extracted texel of the light mip set to zero, so the
// mip chain rebuilt from it carries exactly the energy the exact sum does not. One pass over the
// texels instead of a device copy plus a host round trip of the whole level.
// Beside an extracted block the residual is read from the lat-long source as the bright texels'
// cells are (bright_moments.comp: n x n nearest taps a texel, each source pixel a box), not
// copied from the bilinear cube: bilinear resampling spreads a bright pixel at an extracted
// block's edge into the texels beside it, which are not extracted, and that light was counted
// twice, once more at a coarse texel's centre (issue 22: a 1e6 sun 3 degrees up). There box taps
// partition the source between the two exactly; elsewhere the cube is copied (16 taps a texel
// everywhere made this pass 7x slower on lavapipe).
#version 460
#extension GL_GOOGLE_include_directive : require
#include "bake_interface.h"
#include "cube.glsl"
#include "latlong.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(binding = 0) uniform sampler2DArray src;  // the environment's mip 0, all six faces
layout(binding = 1, rgba32f) uniform writeonly image2DArray mirror;
layout(binding = 2, rgba32f) uniform writeonly image2DArray residual;
layout(std430, binding = 3) readonly buffer Mask { uint extracted[]; };  // per light-mip texel: light_extraction.h
layout(binding = 4) uniform sampler2D equirect;  // the lat-long source, nearest filtering
layout(push_constant) uniform Push { SplitBrightPush p; };

void main() {
    uvec3 id = gl_GlobalInvocationID;
    if (id.x >= p.faceSize || id.y >= p.faceSize) return;
    vec4 v = texelFetch(src, ivec3(id), 0);
    imageStore(mirror, ivec3(id), v);
    if (p.maskSize == 0u) return;
    uint block = p.faceSize / p.maskSize;
    uint i = (id.z * p.maskSize + id.y / block) * p.maskSize + id.x / block;
    if (extracted[i] == 1u) {
        imageStore(residual, ivec3(id), vec4(0.0, 0.0, 0.0, v.a));
        return;
    }
    if (extracted[i] == 0u) {
        imageStore(residual, ivec3(id), v);
        return;
    }
    // The texel's mean radiance over its footprint: taps weighted by their solid angle.
    vec3 sum = vec3(0.0);
    float wsum = 0.0;
    for (uint t = 0u; t < p.taps * p.taps; ++t) {
        vec2 st = (vec2(id.xy) + (vec2(t % p.taps, t / p.taps) + 0.5) / float(p.taps)) / float(p.faceSize);
        vec3 d = cubeDirection(id.z, st);
        float w = cubeAreaDensity(st);
        sum += w * textureLod(equirect, rotatedLatLong(d, p.rotationCos, p.rotationSin), 0.0).rgb;
        wsum += w;
    }
    imageStore(residual, ivec3(id), vec4(sum * (p.intensity / wsum), v.a));
}
