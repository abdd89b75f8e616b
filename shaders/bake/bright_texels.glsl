// The exact GGX sum of the bright texels taken out of the sampled environment
// (light_extraction.h), shared by the sampled prefilter (convolve.comp) and by its interpolation
// to full size (interpolate_prefilter.comp). The including shader declares `lights[]`: pairs of
// (direction, solid angle), (rgb, 0).
#ifndef HELIOGRAPH_BRIGHT_TEXELS_GLSL
#define HELIOGRAPH_BRIGHT_TEXELS_GLSL

// sum_j L_j D(n.h_j) (n.l_j) Omega_j for v = n, so (n.h)^2 = (1 + n.l) / 2; D with its 1/pi.
vec3 brightTexelSum(vec3 n, float alpha, uint first, uint end) {
    float a2 = alpha * alpha;
    vec3 direct = vec3(0.0);
    for (uint j = first; j < end; ++j) {
        vec4 dw = lights[2u * j];
        float c = dot(n, dw.xyz);
        if (c <= 0.0) continue;
        float t = 0.5 * (1.0 + c) * (a2 - 1.0) + 1.0;
        direct += lights[2u * j + 1u].rgb * (a2 / (PI * t * t) * c * dw.w);
    }
    return direct;
}

#endif
