// The cells of a bright texel that a texel's horizon passes through (bright_moments.comp writes
// them). Per bright texel j, kLightCellStride (bake_interface.h) vec4 pairs: 64 cells, (centroid, effective solid
// angle), (rgb, sin^2 of the cone around the centroid holding the cell), then 4 sub-cells of
// each cell (its 2 x 2 quarters), (centroid, effective solid angle), (rgb, 0). A cell wholly
// above or below n's horizon is one point (exact for max(0, n.l) to first order); one the
// horizon passes through is summed over its quarters. The point approximation of a straddling
// cell misses what max(0, n.l) gains over its width (it is convex): cells a quarter the area
// halve the cell size and quarter that error, which near a thin visible cap of a sun is all of
// the error (issue 22: a 1e6 sun 3 degrees up, irradiance 2.1 % -> see horizon_accuracy_test).
// The including shader declares `lightCells[]`.
#ifndef HELIOGRAPH_LIGHT_CELLS_GLSL
#define HELIOGRAPH_LIGHT_CELLS_GLSL

// max(0, n.l), times D(h) without its 1/pi (v = n, so (n.h)^2 = (1 + n.l) / 2) when ggx.
float cellKernel(float c, float a2, bool ggx) {
    if (c <= 0.0) return 0.0;
    if (!ggx) return c;
    float t = 0.5 * (1.0 + c) * (a2 - 1.0) + 1.0;
    return c * a2 / (t * t);
}

// sum over bright texel j's cells of L K(n, l) Omega.
vec3 lightCellSum(vec3 n, uint j, float a2, bool ggx) {
    const uint base = 2u * kLightCellStride * j;
    vec3 sum = vec3(0.0);
    for (uint k = 0u; k < 64u; ++k) {
        vec4 cd = lightCells[base + 2u * k];
        vec4 cr = lightCells[base + 2u * k + 1u];
        float c = dot(n, cd.xyz);
        if (c * c >= cr.w) {
            sum += cr.rgb * (cellKernel(c, a2, ggx) * cd.w);
            continue;
        }
        const uint sub = base + 128u + 8u * k;
        for (uint q = 0u; q < 4u; ++q) {
            vec4 sd = lightCells[sub + 2u * q];
            sum += lightCells[sub + 2u * q + 1u].rgb * (cellKernel(dot(n, sd.xyz), a2, ggx) * sd.w);
        }
    }
    return sum;
}

#endif
