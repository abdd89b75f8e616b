// Every parameter of a bake. Defaults follow the seed (1024 GGX samples, 32^2 irradiance with
// ~2000 samples, 512^2 RG16F BRDF LUT) with the improvements the report chose; `seed()` is the
// seed's method exactly (plain importance sampling from mip 0), kept as the baseline.
#pragma once

#include <cstdint>
#include <string>

namespace heliograph::bake {

enum class LutMethod { Sampled, Quadrature };
// Sampled: cosine-weighted Hammersley samples (the seed). Exact: a sum over every texel of a low
// mip with exact solid angles (shaders/bake/convolve_exact.comp).
// SphericalHarmonics: 3-band SH of the irradianceSourceSize mip, deringed (spherical_harmonics.h),
// on the CPU.
enum class IrradianceMethod { Sampled, Exact, SphericalHarmonics };
// Sampled: GGX filtered importance sampling at every mip (of the residual cube when bright texels
// are extracted). Hybrid (default): an exact sum over a 32^2 mip of the residual (plus the bright
// texels) where the lobe is wide enough and the mip at most maxExactOutputSize, sampling
// elsewhere. `heliograph report` chose it: at r = 0.5 on 64^2 sampling is 2x cheaper than an
// exact sum for equal error, at r >= 0.75 (32^2 and smaller) the exact sum is cheap and better.
enum class PrefilterMethod { Sampled, Hybrid };

struct BakeSettings {
    std::uint32_t cubeSize = 0;  // 0: source height / 2 rounded to a power of two
    std::uint32_t irradianceSize = 32;
    std::uint32_t irradianceSamples = 2048;
    std::uint32_t prefilterSamples = 1024;
    std::uint32_t mips = 0;  // prefiltered mip count; 0: down to 16x16 and at least 5 levels
    std::uint32_t lutSize = 512;
    // Gauss-Legendre nodes per axis (quadrature) or Hammersley points (sampled). At equal cost,
    // 32^2 nodes reach 3.6e-3 worst error against the fp64 table where 1024 samples reach 8.7e-3.
    std::uint32_t lutSamples = 32;
    LutMethod lutMethod = LutMethod::Quadrature;
    IrradianceMethod irradianceMethod = IrradianceMethod::Exact;
    // Face size of the mip the exact irradiance sum runs over. The cosine lobe is wide and the
    // bright texels come back at their own positions, so 16^2 is enough: 2048x1024 -> 512^2,
    // mean / max error 0.05 / 0.26 % studio, 0.08 / 0.24 % potsdamer (32^2: 0.04 / 0.25 %,
    // 0.02 / 0.06 %) at a quarter of the time (125 -> 35 ms on lavapipe).
    std::uint32_t irradianceSourceSize = 16;
    PrefilterMethod prefilterMethod = PrefilterMethod::Hybrid;
    std::uint32_t maxExactSourceSize = 32;  // largest source mip an exact prefilter sum may use
    // Largest prefiltered mip computed by an exact sum. 16: on a 512^2 cube mip 4 (32^2,
    // r = 0.8) is sampled instead, 0.14 / 0.52 % studio and 0.28 / 0.75 % potsdamer against the
    // exact sum's 0.04 / 0.19 % and 0.02 / 0.05 %, in a quarter of its 125 ms.
    std::uint32_t maxExactOutputSize = 16;
    // Bright-texel extraction for the importance-sampled mips (light_extraction.h): texels of the
    // lightSourceSize mip brighter than lightThreshold x the mean, at most maxLightTexels.
    std::uint32_t maxLightTexels = 1024;
    std::uint32_t lightSourceSize = 64;
    float lightThreshold = 2.0f;
    bool filteredImportanceSampling = true;  // false: every sample reads mip 0 (the seed)
    bool rotatePerTexel = false;
    // Sampled mips (samples and bright texels both) are evaluated on the coarsest cube where the
    // GGX lobe's half width at half maximum still spans this many texels at a face centre, then
    // interpolated to the mip's size (seamless bilinear): a prefiltered image is smooth at the
    // lobe's scale, so the finer texels only repeated the work. 0: evaluate at the mip's size.
    // Measured (2048x1024 -> 512^2, mip 1 at r = 0.2; mean / max error): full size 0.54 / 2.68 %
    // studio, 0.23 / 0.59 % potsdamer; 2 (80^2, 10x fewer texels) 0.59 / 2.78 % and
    // 0.25 / 0.95 %; 1.5 0.65 / 2.77 % and 0.29 / 1.93 %; 1 0.98 / 6.8 % and 0.56 / 4.9 %.
    float lobeTexels = 2.0f;
    std::uint32_t equirectSubsamples = 0;  // n x n per cube texel; 0: from the size ratio
    float intensity = 1.0f;
    float rotateDegrees = 0.0f;  // environment rotation about the up axis (+Y)
    std::string preset = "default";

    static BakeSettings seed();
    static std::uint32_t defaultLutSamples(LutMethod m) { return m == LutMethod::Quadrature ? 32u : 1024u; }
};

// Resolved sizes for a source of the given height.
struct BakePlan {
    std::uint32_t cubeSize = 0;
    std::uint32_t envMips = 0;  // full chain
    std::uint32_t prefilteredMips = 0;
    std::uint32_t subsamples = 1;  // equirect -> cube supersampling per axis
    std::uint64_t gpuBytes = 0;    // textures + staging the bake needs at its peak
};

BakePlan planBake(const BakeSettings& settings, std::uint32_t sourceWidth, std::uint32_t sourceHeight);

// Lat-longs taller than this are reduced on the host before upload, by the smallest power of two
// that brings them to twice the cube size or this height, whichever is taller: 2x supersampling
// is what the equirect pass takes for a source of height 2 x cube, and every input up to 4096x2048
// is baked exactly as it is read.
inline constexpr std::uint32_t kLargestUnreducedHeight = 2048;

// How a lat-long of `width` x `height` is baked: its cube size and the host reduction before
// upload. With an automatic cube size (settings.cubeSize 0) the cube is the source rule's
// (planBake) or, where that plan does not fit `freeBytes` of GPU memory, the largest power of two
// that does (the reduction following the cube). An explicit cube size is kept (bakeLatLong refuses
// it if it does not fit). `maxReduction` is the largest power of two dividing width and height.
struct SourcePlan {
    std::uint32_t cubeSize = 0;
    std::uint32_t reduction = 1;
    std::uint32_t width = 0, height = 0;  // the source as uploaded (reduced)
    bool budgetLimited = false;           // the automatic cube was lowered to fit freeBytes
};
SourcePlan planSource(const BakeSettings& settings, std::uint32_t width, std::uint32_t height,
                      std::uint32_t maxReduction, std::uint64_t freeBytes);

// The tallest 2:1 lat-long (height H, width 2H) whose bake fits in `budgetBytes` with these
// settings (planBake's gpuBytes), or 0 when not even 2x1 fits.
std::uint32_t largestLatLongHeight(const BakeSettings& settings, std::uint64_t budgetBytes);

// The source mip size an exact GGX sum needs at `roughness` (the lobe must span >= ~4 texels),
// or 0 when that would exceed `maxSize` and importance sampling is used instead.
std::uint32_t exactSourceSize(double roughness, std::uint32_t maxSize, std::uint32_t envSize);

// The face size a sampled mip of `mipSize` at `roughness` is evaluated at (lobeTexels above):
// the smallest multiple of 8, at least 32, whose centre texel 2 / size fits lobeTexels times
// across the lobe's half width at half maximum in l; mipSize itself when lobeTexels is 0.
std::uint32_t sampledEvaluationSize(double roughness, std::uint32_t mipSize, float lobeTexels);

// The bright texels of a sampled mip are always summed at the mip's own size, never interpolated
// from the coarse cube: across a texel's horizon (the kink of max(0, n.l)) interpolation moved a
// bright source's term into texels that see it at their horizon (studio HDR at r = 0.4: 2.2 % ->
// 8 % max), and at r = 0.25 it flattened the sharp lobe of a small bright source (StinsonBeach
// 4.1 %, rooitou 3.3 %; summed at full size 1.6 % and 1.2 %). The low-contrast residual still
// interpolates well.

// GGX lobe half width at half maximum in l (radians) for v = n: twice the half-vector angle
// where D falls to half its peak, cos^2 = (1 - sqrt2 a^2) / (1 - a^2); pi for wider lobes.
double ggxLobeHalfWidth(double alpha);

// Roughness of prefiltered mip i of n (the mapping the renderer inverts: mip = r (n - 1)).
inline double mipRoughness(std::uint32_t mip, std::uint32_t mipCount) {
    return mipCount > 1 ? double(mip) / double(mipCount - 1) : 0.0;
}

}  // namespace heliograph::bake
