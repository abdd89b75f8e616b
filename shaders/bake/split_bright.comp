// Copies the environment's mip 0 into the prefiltered cube's mip 0 (roughness 0 is a mirror)
// and, when bright texels were extracted, writes the residual cube's mip 0 in the same sweep:
// the environment with the block under each extracted texel of the light mip set to zero, so the
// mip chain rebuilt from it carries exactly the energy the exact sum does not. One pass over the
// texels instead of a device copy plus a host round trip of the whole level.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "bake_interface.h"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(binding = 0) uniform sampler2DArray src;  // the environment's mip 0, all six faces
layout(binding = 1, rgba32f) uniform writeonly image2DArray mirror;
layout(binding = 2, rgba32f) uniform writeonly image2DArray residual;
layout(std430, binding = 3) readonly buffer Mask { uint extracted[]; };  // per light-mip texel
layout(push_constant) uniform Push { SplitBrightPush p; };

void main() {
    uvec3 id = gl_GlobalInvocationID;
    if (id.x >= p.faceSize || id.y >= p.faceSize) return;
    vec4 v = texelFetch(src, ivec3(id), 0);
    imageStore(mirror, ivec3(id), v);
    if (p.maskSize == 0u) return;
    uint block = p.faceSize / p.maskSize;
    uint i = (id.z * p.maskSize + id.y / block) * p.maskSize + id.x / block;
    imageStore(residual, ivec3(id), extracted[i] != 0u ? vec4(0.0, 0.0, 0.0, v.a) : v);
}
