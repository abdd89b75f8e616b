// Builds mip m+1 of a cube from mip m: each texel is the solid-angle-weighted mean of its four
// children, so a mip keeps the radiant power of the level above (a plain mean over-weights the
// face corners, whose texels cover 0.37x the average solid angle).
#version 460
#extension GL_GOOGLE_include_directive : require
#include "bake_interface.h"
#include "cube.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(binding = 0) uniform sampler2DArray src;
layout(binding = 1, rgba32f) uniform writeonly image2DArray dst;
layout(push_constant) uniform Push { DownsamplePush p; };

void main() {
    uvec3 id = gl_GlobalInvocationID;
    if (id.x >= p.dstSize || id.y >= p.dstSize) return;
    uint srcSize = 2u * p.dstSize;
    vec3 sum = vec3(0.0);
    float wsum = 0.0;
    for (uint j = 0u; j < 2u; ++j) {
        for (uint i = 0u; i < 2u; ++i) {
            uvec2 c = 2u * id.xy + uvec2(i, j);
            float w = cubeTexelSolidAngle(c, srcSize);
            sum += w * texelFetch(src, ivec3(ivec2(c), int(id.z)), 0).rgb;
            wsum += w;
        }
    }
    imageStore(dst, ivec3(id), vec4(sum / wsum, 1.0));
}
