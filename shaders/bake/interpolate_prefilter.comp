// A sampled prefiltered mip evaluated on a coarser cube, where the GGX lobe still spans several
// texels (BakeSettings::lobeTexels), brought to the mip's own size by seamless bilinear
// interpolation: a prefiltered image is smooth at the lobe's scale, so evaluating every texel of
// the finer grid would repeat the work for no accuracy.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "bake_interface.h"
#include "cube.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(binding = 0) uniform samplerCube coarse;
layout(binding = 1, rgba32f) uniform writeonly image2DArray dst;
layout(push_constant) uniform Push { InterpolatePrefilterPush p; };

void main() {
    uvec3 id = gl_GlobalInvocationID;
    if (id.x >= p.faceSize || id.y >= p.faceSize) return;
    vec3 n = cubeDirection(id.z, (vec2(id.xy) + 0.5) / float(p.faceSize));
    imageStore(dst, ivec3(id), vec4(textureLod(coarse, n, 0.0).rgb, 1.0));
}
