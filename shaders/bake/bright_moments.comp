// Where each bright texel's light actually is. A texel of the light mip (64^2: 1.4 degrees) is a
// block of mip-0 texels; a point at its centre puts a small source up to half a texel from where
// it is, and wholly above or below a texel's horizon that passes through it (issue 22: 14.5 %
// max error at roughness 1 for a 1e5 sun straddling horizons). One workgroup per bright texel
// splits its block into up to 8 x 8 cells and writes, per cell, the luminance-weighted centroid
// m_c / |m_c| (m_c = sum L_i Omega_i d_i), the effective solid angle Omega_c |m_c| / P_c (so that
// n.m_c is exact for a cell above the horizon) and its mean radiance; and for the texel as a
// whole, the same from the sum of its cells plus sin^2 of the angle from the centroid that holds
// the whole block. The sums (bright_texels.glsl, convolve_exact.comp) take a texel as one point
// where that cone is wholly above or below the horizon (exact to first order) and its cells
// where the horizon passes through it.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "bake_interface.h"
#include "cube.glsl"

layout(local_size_x = 64, local_size_y = 1, local_size_z = 1) in;
layout(binding = 0) uniform sampler2DArray src;  // the environment's mip 0, all six faces
layout(std430, binding = 1) buffer Lights { vec4 lights[]; };  // (dir, solid angle), (rgb, sin^2 of its cone)
layout(std430, binding = 2) readonly buffer Indices { uint lightTexel[]; };  // (face * size + y) * size + x
layout(std430, binding = 3) writeonly buffer Cells { vec4 cells[]; };  // per light 64 x: (dir, solid angle), (rgb, 0)
layout(push_constant) uniform Push { BrightMomentsPush p; };

shared vec4 partial[64];  // (m, P)

const vec3 kLuma = vec3(0.2126, 0.7152, 0.0722);

void main() {
    uint j = gl_WorkGroupID.x, k = gl_LocalInvocationIndex;
    uint i = lightTexel[j];
    uint ls = p.lightSize, block = p.faceSize / p.lightSize, grid = min(block, 8u), cell = block / grid;
    uint face = i / (ls * ls);
    uvec2 origin = uvec2(i % ls, (i / ls) % ls) * block;
    vec4 m = vec4(0.0);
    vec3 rgbOmega = vec3(0.0);
    float omega = 0.0;
    if (k < grid * grid) {
        uvec2 corner = origin + uvec2(k % grid, k / grid) * cell;
        for (uint t = 0u; t < cell * cell; ++t) {
            uvec2 texel = corner + uvec2(t % cell, t / cell);
            vec3 L = texelFetch(src, ivec3(ivec2(texel), int(face)), 0).rgb;
            float o = cubeTexelSolidAngle(texel, p.faceSize);
            float w = max(dot(L, kLuma), 0.0) * o;
            m += w * vec4(cubeDirection(face, (vec2(texel) + 0.5) / float(p.faceSize)), 1.0);
            rgbOmega += L * o;
            omega += o;
        }
        float len = length(m.xyz);
        vec3 centre = cubeDirection(face, (vec2(corner) + 0.5 * float(cell)) / float(p.faceSize));
        bool lit = m.w > 0.0 && len > 0.0;
        cells[2u * (64u * j + k)] = vec4(lit ? m.xyz / len : centre, lit ? omega * min(len / m.w, 1.0) : omega);
        cells[2u * (64u * j + k) + 1u] = vec4(rgbOmega / max(omega, 1e-30), 0.0);
    } else {
        cells[2u * (64u * j + k)] = vec4(0.0);
        cells[2u * (64u * j + k) + 1u] = vec4(0.0);
    }
    partial[k] = m;
    barrier();
    for (uint s = 32u; s > 0u; s >>= 1u) {
        if (k < s) partial[k] += partial[k + s];
        barrier();
    }
    if (k != 0u) return;
    vec4 sum = partial[0];
    float len = length(sum.xyz);
    vec3 dir = sum.w > 0.0 && len > 0.0 ? sum.xyz / len : lights[2u * j].xyz;
    float meanCos = sum.w > 0.0 && len > 0.0 ? min(len / sum.w, 1.0) : 1.0;
    // The cone around the centroid holding the whole block (its four corners; the block is
    // convex on the sphere), a little wider for rounding.
    float cosCone = 1.0;
    for (uint c = 0u; c < 4u; ++c) {
        uvec2 corner = origin + uvec2((c & 1u) != 0u ? block : 0u, (c & 2u) != 0u ? block : 0u);
        cosCone = min(cosCone, dot(dir, cubeDirection(face, vec2(corner) / float(p.faceSize))));
    }
    float sinSq = min(1.0 - cosCone * cosCone, 1.0) * 1.02 + 1e-7;
    lights[2u * j] = vec4(dir, lights[2u * j].w * meanCos);
    lights[2u * j + 1u].w = sinSq;
}
