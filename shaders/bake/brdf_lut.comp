// Pass 4: the split-sum BRDF LUT (Karis 2013). Texel (x, y) holds, for NdotV = (x+0.5)/size and
// roughness = (y+0.5)/size, the scale A and bias B with  integral f cos = F0 * A + B  for
// Schlick's Fresnel, GGX D (alpha = roughness^2) and height-correlated Smith visibility (brdf.glsl,
// the same terms the renderer uses).
//   method 0: GGX importance sampling with a Hammersley set (the seed's 1024 samples);
//   method 1: Gauss-Legendre quadrature over (xi = the GGX CDF of theta_h, phi) with the horizon
//             in closed form: NdotL > 0 holds for every phi when theta_h < pi/4 - theta_v/2, for
//             |phi| < acos(c) up to pi/4 + theta_v/2, and nowhere above, so each piece is smooth
//             in phi (no kink of max(0, NdotL) between nodes, which limited the plain tensor rule
//             to 1.6e-2 at grazing NdotV) and the square-root ends of the partial piece are
//             smoothed by a smoothstep map of its xi nodes. Max |error| 1.3e-3 at 32 x 32
//             evaluations against the fp64 reference (brdf_reference.h) over the whole square.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "bake_interface.h"
#include "brdf.glsl"
#include "hammersley.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(binding = 0, rgba32f) uniform writeonly image2D lut;
layout(std430, binding = 1) readonly buffer Nodes { vec2 gaussLegendre[]; };  // (node in [0,1], weight)
layout(push_constant) uniform Push { BrdfLutPush p; };

// Contribution of one half-vector sample drawn from the GGX pdf: (1-Fc) and Fc times
// f cos / pdf = 4 V NoL VoH / NoH.
vec2 sampleTerm(vec3 h, vec3 v, float NoV, float alpha) {
    vec3 l = 2.0 * dot(v, h) * h - v;
    float NoL = l.z;
    float NoH = h.z;
    // dot(v, h) of two unit vectors rounds to just above 1 where h ~ v (NdotV ~ 1, small
    // roughness), and pow() of the negative 1 - VoH is NaN (undefined in GLSL): that was the
    // curve of ~100 NaN texels in the default LUT. Both are clamped to [0, 1].
    float VoH = clamp(dot(v, h), 0.0, 1.0);
    if (NoL <= 0.0 || NoH <= 0.0) return vec2(0.0);
    float g = 4.0 * visibilitySmithGgxCorrelated(NoV, min(NoL, 1.0), alpha) * min(NoL, 1.0) * VoH / NoH;
    float fc = pow(1.0 - VoH, 5.0);
    return vec2((1.0 - fc) * g, fc * g);
}

// xi (the GGX CDF) at which the half vector makes angle acos(cosTheta) with the normal.
float ggxCdf(float cosTheta, float a2) {
    float c2 = cosTheta * cosTheta;
    return (1.0 - c2) / (1.0 - c2 + a2 * c2);
}

// Nodes and weights of an m-point rule come from the table's rule of that size: the table holds
// the rules of n, 3n/8 and n - 3n/8 points back to back (stages/bake/baker_lut_sky.cpp).
vec2 quadrature(vec3 v, float NoV, float alpha, uint n) {
    float a2 = alpha * alpha;
    float sinV = v.x, thetaV = acos(NoV);
    float xi1 = ggxCdf(cos(0.25 * PI - 0.5 * thetaV), a2), xi2 = ggxCdf(cos(0.25 * PI + 0.5 * thetaV), a2);
    uint n1 = max(1u, (3u * n) / 8u), n2 = n - n1;
    uint phiRule = 0u, rule1 = n, rule2 = n + n1;
    vec2 ab = vec2(0.0);
    for (uint piece = 0u; piece < 2u; ++piece) {
        uint m = piece == 0u ? n1 : n2, rule = piece == 0u ? rule1 : rule2;
        float x0 = piece == 0u ? 0.0 : xi1, x1 = piece == 0u ? xi1 : xi2;
        for (uint j = 0u; j < m; ++j) {
            float u = gaussLegendre[rule + j].x, uw = gaussLegendre[rule + j].y;
            float xi = piece == 0u ? x0 + (x1 - x0) * u : x0 + (x1 - x0) * u * u * (3.0 - 2.0 * u);
            float wXi = (x1 - x0) * uw * (piece == 0u ? 1.0 : 6.0 * u * (1.0 - u));
            float denom = 1.0 + (alpha - 1.0) * ((alpha + 1.0) * xi);
            float cosH = sqrt((1.0 - xi) / denom), sinH = sqrt(a2 * xi / denom);
            float phiMax = PI;
            if (piece == 1u && sinV * sinH > 0.0) {
                float c = (NoV / (2.0 * cosH) - NoV * cosH) / (sinV * sinH);
                phiMax = acos(clamp(c, -1.0, 1.0));
            }
            for (uint i = 0u; i < n; ++i) {
                float phi = gaussLegendre[phiRule + i].x * phiMax;
                vec3 h = vec3(sinH * cos(phi), sinH * sin(phi), cosH);
                // phi over [0, pi] stands for [-pi, pi]; d(xi_phi) = d(phi) / 2 pi, twice.
                ab += (wXi * gaussLegendre[phiRule + i].y * phiMax / PI) * sampleTerm(h, v, NoV, alpha);
            }
        }
    }
    return ab;
}

void main() {
    uvec2 id = gl_GlobalInvocationID.xy;
    if (id.x >= p.size || id.y >= p.size) return;
    float NoV = (float(id.x) + 0.5) / float(p.size);
    float roughness = (float(id.y) + 0.5) / float(p.size);
    float alpha = roughness * roughness;
    vec3 v = vec3(sqrt(1.0 - NoV * NoV), 0.0, NoV);
    vec2 ab = vec2(0.0);
    if (p.method == 0u) {
        for (uint i = 0u; i < p.sampleCount; ++i)
            ab += sampleTerm(importanceSampleGgx(hammersley(i, p.sampleCount), alpha), v, NoV, alpha);
        ab /= float(p.sampleCount);
    } else {
        ab = quadrature(v, NoV, alpha, p.sampleCount);
    }
    imageStore(lut, ivec2(id), vec4(ab, 0.0, 1.0));
}
