// Irradiance and wide-lobe GGX prefiltering by exact summation over every texel of a low cube
// mip (the mip chain preserves radiant power, so nothing bright is ever missed, unlike sampling):
//   out(n) = sum_t L_t K(n, w_t) Omega_t / sum_t K(n, w_t) Omega_t
// with K = max(0, n.w) (irradiance, stored as E / pi) or K = D_ggx(n.h) max(0, n.w) (prefilter,
// v = n). Source texel directions and exact solid angles come from a table (sample_tables.cpp).
// Normalising by the summed kernel makes a constant environment exact at any source size.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "bake_interface.h"
#include "brdf.glsl"
#include "constants.glsl"
#include "cube.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(binding = 0) uniform sampler2DArray src;  // one mip of the environment, all six faces
layout(binding = 1, rgba32f) uniform writeonly image2DArray dst;
layout(std430, binding = 2) readonly buffer Texels { vec4 texels[]; };  // (direction, solid angle)
layout(std430, binding = 3) readonly buffer Tiles { vec4 tileCones[]; };  // per 64 texels: (axis, half-angle)
// (centroid, effective solid angle), (rgb, sin^2 of its cone), and per light the cells of its
// footprint (light_cells.glsl): bright_moments.comp
layout(std430, binding = 4) readonly buffer Lights { vec4 lights[]; };
layout(std430, binding = 5) readonly buffer LightCells { vec4 lightCells[]; };
layout(push_constant) uniform Push { ConvolveExactPush p; };
#include "light_cells.glsl"

// The kernel K(n, l) Omega without constants (the normalisation removes them).
float kernel(vec3 n, vec3 l, float omega) {
    float c = dot(n, l);
    if (c <= 0.0) return 0.0;
    float k = c * omega;
    if (p.ggx != 0u) {
        // h = (n + l) / |n + l| gives (n.h)^2 = (1 + n.l) / 2: no normalisation needed.
        float a2 = p.alpha * p.alpha;
        float t = 0.5 * (1.0 + c) * (a2 - 1.0) + 1.0;
        k *= a2 / (t * t);
    }
    return k;
}

shared vec4 tileDir[64];
shared vec3 tileRadiance[64];

void main() {
    uvec3 id = gl_GlobalInvocationID;
    bool inside = id.x < p.faceSize && id.y < p.faceSize;
    vec3 n = cubeDirection(id.z, (vec2(min(id.xy, uvec2(p.faceSize - 1u))) + 0.5) / float(p.faceSize));
    uint q = p.srcSize;
    uint total = 6u * q * q;
    // The cone of this workgroup's output directions (uniform across the group, so skipping a
    // tile below keeps the barriers in uniform control flow).
    uvec2 lo = gl_WorkGroupID.xy * 8u, hi = min(lo + 8u, uvec2(p.faceSize));
    vec3 axis;
    float spread;
    texelBlockCone(id.z, lo, hi, p.faceSize, axis, spread);
    vec3 sum = vec3(0.0);
    float wsum = 0.0;
    // The workgroup walks the source texels in tiles of 64 held in shared memory: each texel is
    // fetched once per workgroup instead of once per invocation.
    for (uint base = 0u; base < total; base += 64u) {
        // A tile entirely behind every direction of the group adds nothing (both kernels carry
        // max(0, n.l)): about half the sphere is skipped.
        if (conesFacingAway(axis, spread, tileCones[base / 64u])) continue;
        uint t = base + gl_LocalInvocationIndex;
        if (t < total) {
            tileDir[gl_LocalInvocationIndex] = texels[t];
            tileRadiance[gl_LocalInvocationIndex] = texelFetch(src, ivec3(int(t % q), int((t / q) % q), int(t / (q * q))), 0).rgb;
        }
        barrier();
        uint count = min(64u, total - base);
        for (uint i = 0u; i < count; ++i) {
            vec4 d = tileDir[i];
            float k = kernel(n, d.xyz, d.w);
            sum += k * tileRadiance[i];
            wsum += k;
        }
        barrier();
    }
    // Bright texels taken out of the source come back at their own (finer) positions; one whose
    // footprint straddles n's horizon comes back cell by cell, with its part above it. Their
    // solid angle is already in wsum: the residual still covers the whole sphere, with zeros.
    for (uint j = 0u; j < p.lightCount; ++j) {
        vec4 dw = lights[2u * j];
        vec4 rgbs = lights[2u * j + 1u];
        float c = dot(n, dw.xyz);
        if (c * c >= rgbs.w) {
            sum += kernel(n, dw.xyz, dw.w) * rgbs.rgb;
            continue;
        }
        sum += lightCellSum(n, j, p.alpha * p.alpha, p.ggx != 0u);
    }
    if (inside) imageStore(dst, ivec3(id), vec4(sum / max(wsum, 1e-30), 1.0));
}
