// Push-constant blocks shared by the bake's C++ and GLSL, so the two layouts cannot drift.
// Members are 4-byte scalars only: std430 push-constant layout then equals the C++ layout.
#ifndef HELIOGRAPH_BAKE_INTERFACE_H
#define HELIOGRAPH_BAKE_INTERFACE_H

#ifdef __cplusplus
#include <cstdint>
namespace heliograph::bake {
using uint = std::uint32_t;
#define HELIOGRAPH_CONST inline constexpr
#else
#define HELIOGRAPH_CONST const
#endif

// vec4 pairs per bright texel in the light-cells buffer: 64 cells and 4 quarters of each
// (bright_moments.comp writes them, light_cells.glsl sums them).
HELIOGRAPH_CONST uint kLightCellStride = 64u + 256u;

struct EquirectToCubePush {
    uint faceSize;      // output cube face size (texels)
    uint subsamples;    // n: n x n supersamples per cube texel (anti-aliasing)
    float intensity;    // multiplies the source radiance
    float rotationCos;  // rotation of the environment about +Y: lookup = R(-angle) * direction
    float rotationSin;
};

struct DownsamplePush {
    uint dstSize;  // destination mip face size; the source mip is twice as large
};

// Irradiance and GGX prefiltering share one kernel: out = scale * sum_i w_i L(T*s_i.xyz, lod_i).
struct ConvolvePush {
    uint faceSize;       // output face size
    uint sampleCount;    // entries in the sample table
    uint rotatePerTexel; // 1: rotate the sample set about N by a per-texel hashed angle
    float weightScale;   // 1 / sum of weights
    uint logOutput;      // 1: store log(max(sum, 1e-30)), for interpolation in log space
    uint lightCount;     // bright texels summed exactly (removed from the sampled environment)
    float lightScale;    // 1 / (4 W), W = the sample table's weight sum / sample count
    float alpha;         // GGX alpha of this mip, for the exact light sum
};

// The mirror mip 0 and the residual without the bright texels (shaders/bake/split_bright.comp).
struct SplitBrightPush {
    uint faceSize;      // environment mip 0 face size
    uint maskSize;      // face size of the light mip the mask indexes; 0: no residual to write
    uint taps;          // n: a residual texel is n x n nearest taps of the source
    float intensity;    // as EquirectToCubePush: the source's scale and rotation about +Y
    float rotationCos;
    float rotationSin;
};

// Each bright texel's centroid and footprint from its block of mip 0 (shaders/bake/bright_moments.comp).
struct BrightMomentsPush {
    uint faceSize;      // environment mip 0 face size
    uint lightSize;     // face size of the light mip the bright texels were taken from
    uint taps;          // n: each mip-0 texel of a bright texel is read as n x n taps of the source
    float intensity;    // as EquirectToCubePush: the source's scale and rotation about +Y
    float rotationCos;
    float rotationSin;
};

// A sampled prefiltered mip evaluated on a coarser cube and interpolated to its own size
// (shaders/bake/interpolate_prefilter.comp).
struct InterpolatePrefilterPush {
    uint faceSize;     // output face size
    uint lightCount;   // bright texels summed here at full size (0: they were summed coarsely)
    float lightScale;  // as ConvolvePush
    float alpha;       // as ConvolvePush
};

struct ConvolveExactPush {
    uint faceSize;  // output face size
    uint srcSize;   // face size of the source mip summed over
    uint ggx;       // 0: cosine kernel (irradiance), 1: GGX D x cosine (prefilter)
    float alpha;    // GGX alpha = roughness^2
    uint lightCount;  // bright texels added exactly (the source mip is the residual without them)
};

struct BrdfLutPush {
    uint size;         // LUT is size x size: x = NdotV, y = roughness, at texel centres
    uint sampleCount;  // Hammersley points per texel (sampled method)
    uint method;       // 0 = GGX importance sampling, 1 = Gauss-Legendre quadrature in (cos theta_h, phi)
};

struct SkyPush {
    uint width;
    uint height;
    uint subsamples;
    float sunX, sunY, sunZ;     // unit direction towards the sun
    float sunCosRadius;         // cos of the sun's angular radius
    float sunR, sunG, sunB;     // sun radiance
    float zenithR, zenithG, zenithB;
    float horizonR, horizonG, horizonB;
    float groundR, groundG, groundB;
};

#ifdef __cplusplus
}  // namespace heliograph::bake
#endif

#endif
