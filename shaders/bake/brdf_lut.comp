// Pass 4: the split-sum BRDF LUT (Karis 2013). Texel (x, y) holds, for NdotV = (x+0.5)/size and
// roughness = (y+0.5)/size, the scale A and bias B with  integral f cos = F0 * A + B  for
// Schlick's Fresnel, GGX D (alpha = roughness^2) and height-correlated Smith visibility (brdf.glsl,
// the same terms the renderer uses).
//   method 0: GGX importance sampling with a Hammersley set (the seed's 1024 samples);
//   method 1: tensor Gauss-Legendre quadrature over (cos theta_h mapped through the GGX CDF, phi):
//             deterministic, and far more accurate per evaluation than sampling.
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
    float VoH = max(dot(v, h), 0.0);
    if (NoL <= 0.0 || NoH <= 0.0) return vec2(0.0);
    float g = 4.0 * visibilitySmithGgxCorrelated(NoV, NoL, alpha) * NoL * VoH / NoH;
    float fc = pow(1.0 - VoH, 5.0);
    return vec2((1.0 - fc) * g, fc * g);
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
        // The GGX-sampled estimator is an integral over xi in [0,1]^2 of sampleTerm; integrate it
        // with Gauss-Legendre nodes in both coordinates (phi symmetric: only [0, 1/2] needed).
        uint n = p.sampleCount;
        for (uint j = 0u; j < n; ++j) {
            for (uint i = 0u; i < n; ++i) {
                vec2 xi = vec2(0.5 * gaussLegendre[i].x, gaussLegendre[j].x);
                float w = 0.5 * gaussLegendre[i].y * gaussLegendre[j].y;
                ab += 2.0 * w * sampleTerm(importanceSampleGgx(xi, alpha), v, NoV, alpha);
            }
        }
    }
    imageStore(lut, ivec2(id), vec4(ab, 0.0, 1.0));
}
