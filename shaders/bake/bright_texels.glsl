// The exact GGX sum of the bright texels taken out of the sampled environment
// (light_extraction.h), shared by the sampled prefilter (convolve.comp) and by its interpolation
// to full size (interpolate_prefilter.comp). The including shader declares `lights[]`: pairs of
// (centroid direction, effective solid angle), (rgb, sin^2 of the cone holding its footprint),
// `lightCells[]`: per bright texel the cells of its footprint (light_cells.glsl), and `lightCones[]`: per run of 64, (axis, half-angle).
#ifndef HELIOGRAPH_BRIGHT_TEXELS_GLSL
#define HELIOGRAPH_BRIGHT_TEXELS_GLSL
#include "light_cells.glsl"

// The GGX kernel D(h) max(0, n.l) for v = n, so (n.h)^2 = (1 + n.l) / 2; D with its 1/pi.
float ggxKernel(float c, float a2) {
    if (c <= 0.0) return 0.0;
    float t = 0.5 * (1.0 + c) * (a2 - 1.0) + 1.0;
    return a2 / (PI * t * t) * c;
}

// sum_j L_j D(n.h_j) max(0, n.l_j) Omega_j. A bright texel whose cone (bright_moments.comp)
// reaches across n's horizon is summed over its cells instead (light_cells.glsl): it counts with
// its part above the horizon, not wholly or not at all.
vec3 brightTexelSum(vec3 n, float alpha, uint first, uint end) {
    float a2 = alpha * alpha;
    vec3 direct = vec3(0.0);
    for (uint j = first; j < end; ++j) {
        vec4 dw = lights[2u * j];
        vec4 rgbs = lights[2u * j + 1u];
        float c = dot(n, dw.xyz);
        if (c * c >= rgbs.w) {
            if (c > 0.0) direct += rgbs.rgb * (ggxKernel(c, a2) * dw.w);
            continue;
        }
        direct += lightCellSum(n, j, a2, true) * (1.0 / PI);
    }
    return direct;
}

// The same sum over the bright texels the workgroup's texels can see: runs of 64 entirely below
// the horizon of every texel of the workgroup add exactly nothing and are skipped (about half).
vec3 visibleBrightTexelSum(vec3 n, float alpha, uint count, uint face, uint faceSize) {
    uvec2 lo = gl_WorkGroupID.xy * 8u, hi = min(lo + 8u, uvec2(faceSize));
    vec3 axis;
    float spread;
    texelBlockCone(face, lo, hi, faceSize, axis, spread);
    vec3 direct = vec3(0.0);
    for (uint base = 0u; base < count; base += 64u)
        if (!conesFacingAway(axis, spread, lightCones[base / 64u]))
            direct += brightTexelSum(n, alpha, base, min(base + 64u, count));
    return direct;
}

#endif
