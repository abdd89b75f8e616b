// The GGX terms shared by the BRDF LUT bake and the renderer (one definition, so the LUT and the
// shading cannot disagree): alpha = roughness^2, Smith visibility height-correlated (Heitz 2014).
#ifndef HELIOGRAPH_BRDF_GLSL
#define HELIOGRAPH_BRDF_GLSL
#include "constants.glsl"

// GGX half-vector sample in tangent space (z = normal) for xi in [0,1)^2.
// (a-1)(a+1) instead of a*a-1 keeps precision near alpha = 1 (Filament's note).
vec3 importanceSampleGgx(vec2 xi, float alpha) {
    float phi = TWO_PI * xi.x;
    float denom = 1.0 + (alpha - 1.0) * ((alpha + 1.0) * xi.y);
    float cosTheta = sqrt((1.0 - xi.y) / denom);
    // sin^2 = alpha^2 xi / denom directly: 1 - cos^2 cancels catastrophically for tiny alpha
    // and tilts H by ~sqrt(ulp) = 3e-4 rad, which is larger than a grazing NdotV.
    float sinTheta = sqrt(alpha * alpha * xi.y / denom);
    return vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta);
}

// V = G / (4 NoL NoV), height-correlated Smith for GGX.
float visibilitySmithGgxCorrelated(float NoV, float NoL, float alpha) {
    float a2 = alpha * alpha;
    float ggxV = NoL * sqrt(NoV * NoV * (1.0 - a2) + a2);
    float ggxL = NoV * sqrt(NoL * NoL * (1.0 - a2) + a2);
    return 0.5 / max(ggxV + ggxL, 1e-12);
}

// GGX normal distribution in a cancellation-free form: 1 - NoH^2 = |n x h|^2 would be better
// still, but callers here pass NoH only.
float distributionGgx(float NoH, float alpha) {
    float a2 = alpha * alpha;
    float d = (NoH * a2 - NoH) * NoH + 1.0;
    return a2 / (PI * d * d);
}

#endif
