// A sampled prefiltered mip evaluated on a coarser cube, where the GGX lobe still spans several
// texels (BakeSettings::lobeTexels), brought to the mip's own size by seamless bilinear
// interpolation: a prefiltered image is smooth at the lobe's scale, so evaluating every texel of
// the finer grid would repeat the work for no accuracy. The coarse cube holds log radiance: the
// GGX tail around a bright source is close to a power law, which log interpolation follows far
// better (studio HDR, r = 0.2: mean error 0.53 -> 0.47 %; potsdamer max 1.88 -> 1.57 %).
// The bright texels are summed here, at full size (bake_settings.h says why).
#version 460
#extension GL_GOOGLE_include_directive : require
#include "bake_interface.h"
#include "cube.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(binding = 0) uniform samplerCube coarse;
layout(binding = 1, rgba32f) uniform writeonly image2DArray dst;
layout(std430, binding = 2) readonly buffer Lights { vec4 lights[]; };  // bright_texels.glsl
layout(std430, binding = 3) readonly buffer LightCones { vec4 lightCones[]; };  // per 64 lights: (axis, half-angle)
layout(std430, binding = 4) readonly buffer LightCells { vec4 lightCells[]; };  // bright_texels.glsl
layout(push_constant) uniform Push { InterpolatePrefilterPush p; };
#include "constants.glsl"
#include "bright_texels.glsl"

void main() {
    uvec3 id = gl_GlobalInvocationID;
    if (id.x >= p.faceSize || id.y >= p.faceSize) return;
    vec3 n = cubeDirection(id.z, (vec2(id.xy) + 0.5) / float(p.faceSize));
    vec3 sum = exp(textureLod(coarse, n, 0.0).rgb);
    if (p.lightCount > 0u) sum += visibleBrightTexelSum(n, p.alpha, p.lightCount, id.z, p.faceSize) * p.lightScale;
    imageStore(dst, ivec3(id), vec4(sum, 1.0));
}
