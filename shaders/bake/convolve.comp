// Passes 2 and 3 (irradiance and GGX prefiltering) as one kernel over a precomputed sample table
// (stages/bake/sample_tables.cpp): each entry is a tangent-space direction (z = the texel's
// direction N), the source mip to read it from (filtered importance sampling picks a coarser mip
// for a low-density sample, Krivanek & Colbert 2008), and a weight. The table is the same for
// every texel, so the per-sample work here is a basis change and one trilinear fetch.
// Optionally the brightest texels of the environment (extracted on the CPU, removed from the
// sampled cube) are added back by an exact sum with the GGX kernel: sampling alone turns small
// bright sources (softboxes, the sun) into noise.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "bake_interface.h"
#include "constants.glsl"
#include "cube.glsl"
#include "hammersley.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(binding = 0) uniform samplerCube env;
layout(binding = 1, rgba32f) uniform writeonly image2DArray dst;
layout(std430, binding = 2) readonly buffer Samples { vec4 samples[]; };  // (dir.xyz, lod), (w, 0, 0, 0)
layout(std430, binding = 3) readonly buffer Lights { vec4 lights[]; };  // bright_texels.glsl
layout(std430, binding = 4) readonly buffer LightCones { vec4 lightCones[]; };  // per 64 lights: (axis, half-angle)
layout(std430, binding = 5) readonly buffer LightCells { vec4 lightCells[]; };  // bright_texels.glsl
layout(push_constant) uniform Push { ConvolvePush p; };
#include "bright_texels.glsl"

void main() {
    uvec3 id = gl_GlobalInvocationID;
    if (id.x >= p.faceSize || id.y >= p.faceSize) return;
    vec3 n = cubeDirection(id.z, (vec2(id.xy) + 0.5) / float(p.faceSize));
    vec3 t, b;
    orthonormalBasis(n, t, b);
    if (p.rotatePerTexel != 0u) {
        // Decorrelate neighbouring texels: the shared point set otherwise prints the same
        // pattern into every texel (swirl artifacts); rotation turns that into fine noise.
        uint h = hash32(id.x + p.faceSize * (id.y + p.faceSize * id.z));
        float angle = float(h) * (TWO_PI / 4294967296.0);
        float c = cos(angle), s = sin(angle);
        vec3 t2 = c * t + s * b;
        b = -s * t + c * b;
        t = t2;
    }
    vec3 sum = vec3(0.0);
    for (uint i = 0u; i < p.sampleCount; ++i) {
        vec4 dl = samples[2u * i];
        float w = samples[2u * i + 1u].x;
        vec3 l = t * dl.x + b * dl.y + n * dl.z;
        sum += w * textureLod(env, l, dl.w).rgb;
    }
    sum *= p.weightScale;
    if (p.lightCount > 0u) sum += visibleBrightTexelSum(n, p.alpha, p.lightCount, id.z, p.faceSize) * p.lightScale;
    if (p.logOutput != 0u) sum = log(max(sum, vec3(1e-30)));
    imageStore(dst, ivec3(id), vec4(sum, 1.0));
}
