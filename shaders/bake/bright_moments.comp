// Where each bright texel's light actually is. A texel of the light mip (64^2: 1.4 degrees) is a
// block of mip-0 texels; a point at its centre puts a small source up to half a texel from where
// it is, and wholly above or below a texel's horizon that passes through it (issue 22: 14.5 %
// max error at roughness 1 for a 1e5 sun straddling horizons). One workgroup per bright texel
// splits its block into up to 8 x 8 cells, each of 2 x 2 quarters (light_cells.glsl), and writes,
// per cell and per quarter, the luminance-weighted centroid
// m_c / |m_c| (m_c = sum L_i Omega_i d_i), the effective solid angle Omega_c |m_c| / P_c (so that
// n.m_c is exact for a cell above the horizon) and its mean radiance; and for the texel as a
// whole, the same from the sum of its cells plus sin^2 of the angle from the centroid that holds
// the whole block. The sums (bright_texels.glsl, convolve_exact.comp) take a texel as one point
// where that cone is wholly above or below the horizon (exact to first order) and its cells
// where the horizon passes through it, and likewise a cell and its quarters.
// The cells read the lat-long source itself (n x n nearest taps per mip-0 texel: each source
// pixel is a box of constant radiance, as the fp64 reference takes it), not the cube: the cube's
// bilinear resampling widens a small source by about a source pixel, and what that adds above a
// horizon (max(0, n.l) is convex) does not cancel what it takes below. For a 1e6 sun 3 degrees
// above the ground it made the irradiance of texels seeing the sun at their horizon 3.2 % too
// bright (issue 22); the light stays where the source has it, and the residual (the cube outside
// the extracted blocks) is unchanged.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "bake_interface.h"
#include "cube.glsl"
#include "latlong.glsl"

layout(local_size_x = 64, local_size_y = 1, local_size_z = 1) in;
layout(binding = 0) uniform sampler2D equirect;  // the lat-long source, nearest filtering
layout(std430, binding = 1) buffer Lights { vec4 lights[]; };  // (dir, solid angle), (rgb, sin^2 of its cone)
layout(std430, binding = 2) readonly buffer Indices { uint lightTexel[]; };  // (face * size + y) * size + x
layout(std430, binding = 3) buffer Cells { vec4 cells[]; };  // per light: light_cells.glsl
layout(push_constant) uniform Push { BrightMomentsPush p; };

shared vec4 partial[64];  // (m, P)
shared vec4 partialRadiance[64];  // (sum L Omega, sum Omega)

const vec3 kLuma = vec3(0.2126, 0.7152, 0.0722);

struct Moments {
    vec4 m;         // (sum L_lum Omega d, sum L_lum Omega)
    vec3 rgbOmega;  // sum L Omega
    float omega;    // sum Omega
};

// The square of face texels [lo, lo + side) (texel units) read as p.taps x p.taps nearest taps of
// the source per texel.
Moments tapMoments(uint face, vec2 lo, float side) {
    Moments r = Moments(vec4(0.0), vec3(0.0), 0.0);
    uint count = uint(side * float(p.taps) + 0.5);
    float step = 1.0 / float(p.taps);
    float area = pow(2.0 * step / float(p.faceSize), 2.0);  // of a tap, in face coordinates
    for (uint t = 0u; t < count * count; ++t) {
        vec2 st = (lo + (vec2(t % count, t / count) + 0.5) * step) / float(p.faceSize);
        vec3 d = cubeDirection(face, st);
        vec3 L = textureLod(equirect, rotatedLatLong(d, p.rotationCos, p.rotationSin), 0.0).rgb * p.intensity;
        float o = area * cubeAreaDensity(st);
        r.m += max(dot(L, kLuma), 0.0) * o * vec4(d, 1.0);
        r.rgbOmega += L * o;
        r.omega += o;
    }
    return r;
}

// Writes (centroid, effective solid angle), (mean radiance, 0) at `at`; returns the centroid.
vec3 writeCell(uint at, Moments c, vec3 centre) {
    float len = length(c.m.xyz);
    bool lit = c.m.w > 0.0 && len > 0.0;
    vec3 dir = lit ? c.m.xyz / len : centre;
    cells[at] = vec4(dir, lit ? c.omega * min(len / c.m.w, 1.0) : c.omega);
    cells[at + 1u] = vec4(c.rgbOmega / max(c.omega, 1e-30), 0.0);
    return dir;
}

// sin^2 of the cone around `dir` holding face texels [lo, hi) (its four corners: the square is
// convex on the sphere), a little wider for rounding.
float coneSinSq(uint face, vec3 dir, uvec2 lo, uvec2 hi) {
    float cosCone = 1.0;
    for (uint c = 0u; c < 4u; ++c) {
        uvec2 corner = uvec2((c & 1u) != 0u ? hi.x : lo.x, (c & 2u) != 0u ? hi.y : lo.y);
        cosCone = min(cosCone, dot(dir, cubeDirection(face, vec2(corner) / float(p.faceSize))));
    }
    return min(1.0 - cosCone * cosCone, 1.0) * 1.02 + 1e-7;
}

void main() {
    uint j = gl_WorkGroupID.x, k = gl_LocalInvocationIndex;
    uint i = lightTexel[j];
    uint ls = p.lightSize, block = p.faceSize / p.lightSize, grid = min(block, 8u), cell = block / grid;
    uint face = i / (ls * ls);
    uvec2 origin = uvec2(i % ls, (i / ls) % ls) * block;
    vec4 m = vec4(0.0), radiance = vec4(0.0);
    const uint base = 2u * kLightCellStride * j;
    if (k < grid * grid) {
        uvec2 corner = origin + uvec2(k % grid, k / grid) * cell;
        // The cell's four quarters (sub-cells), then the cell as their sum.
        Moments cellSum = Moments(vec4(0.0), vec3(0.0), 0.0);
        for (uint q = 0u; q < 4u; ++q) {
            vec2 lo = vec2(corner) + 0.5 * float(cell) * vec2(q & 1u, q >> 1u);
            Moments quarter = tapMoments(face, lo, 0.5 * float(cell));
            writeCell(base + 128u + 8u * k + 2u * q, quarter, cubeDirection(face, (lo + 0.25 * float(cell)) / float(p.faceSize)));
            cellSum.m += quarter.m;
            cellSum.rgbOmega += quarter.rgbOmega;
            cellSum.omega += quarter.omega;
        }
        vec3 centre = cubeDirection(face, (vec2(corner) + 0.5 * float(cell)) / float(p.faceSize));
        vec3 dir = writeCell(base + 2u * k, cellSum, centre);
        cells[base + 2u * k + 1u].w = coneSinSq(face, dir, corner, corner + cell);
        m = cellSum.m;
        radiance = vec4(cellSum.rgbOmega, cellSum.omega);
    } else {
        cells[base + 2u * k] = vec4(0.0);
        cells[base + 2u * k + 1u] = vec4(0.0);
        for (uint q = 0u; q < 8u; ++q) cells[base + 128u + 8u * k + q] = vec4(0.0);
    }
    partial[k] = m;
    partialRadiance[k] = radiance;
    barrier();
    for (uint s = 32u; s > 0u; s >>= 1u) {
        if (k < s) {
            partial[k] += partial[k + s];
            partialRadiance[k] += partialRadiance[k + s];
        }
        barrier();
    }
    if (k != 0u) return;
    vec4 sum = partial[0];
    float len = length(sum.xyz);
    vec3 dir = sum.w > 0.0 && len > 0.0 ? sum.xyz / len : lights[2u * j].xyz;
    float meanCos = sum.w > 0.0 && len > 0.0 ? min(len / sum.w, 1.0) : 1.0;
    // The texel's radiance and solid angle from the same taps as its cells, not from the cube's
    // light mip the host chose it by: wholly above a horizon it carries exactly its cells' light.
    vec4 total = partialRadiance[0];
    lights[2u * j] = vec4(dir, total.w * meanCos);
    lights[2u * j + 1u] = vec4(total.rgb / max(total.w, 1e-30), coneSinSq(face, dir, origin, origin + block));
}
