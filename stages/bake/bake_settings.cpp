#include "stages/bake/bake_settings.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace heliograph::bake {

BakeSettings BakeSettings::seed() {
    BakeSettings s;
    s.filteredImportanceSampling = false;
    s.irradianceMethod = IrradianceMethod::Sampled;
    s.prefilterMethod = PrefilterMethod::Sampled;
    s.maxLightTexels = 0;
    s.rotatePerTexel = false;
    s.lobeTexels = 0.0f;
    s.lutMethod = LutMethod::Sampled;
    s.lutSamples = 1024;
    s.prefilterSamples = 1024;
    s.irradianceSamples = 2048;
    s.preset = "seed";
    return s;
}

std::uint32_t exactSourceSize(double roughness, std::uint32_t maxSize, std::uint32_t envSize) {
    double alpha = roughness * roughness;
    // Angular width of the GGX lobe in l (about twice the half-vector spread atan(alpha)), and
    // the face size whose texels (pi/2 / q across) put four of them across it.
    double width = 2.0 * std::atan(alpha);
    if (width <= 0) return 0;
    double q = 4.0 * (3.14159265358979 / 2.0) / width;
    // At least 32: a bright source straddling the horizon (the kink of max(0, n.l)) needs fine
    // texels even under a wide lobe (16^2 left 34% peak error on the studio HDR, 32^2 4%).
    std::uint32_t size = std::max(32u, std::bit_ceil(static_cast<std::uint32_t>(std::ceil(q))));
    if (size > maxSize || size > envSize) return 0;
    return size;
}

double ggxLobeHalfWidth(double alpha) {
    const double a2 = alpha * alpha;
    if (a2 <= 0.0) return 0.0;
    if (std::sqrt(2.0) * a2 >= 1.0) return std::numbers::pi;
    double c2 = (1.0 - std::sqrt(2.0) * a2) / (1.0 - a2);
    return 2.0 * std::acos(std::sqrt(std::clamp(c2, 0.0, 1.0)));
}

std::uint32_t sampledEvaluationSize(double roughness, std::uint32_t mipSize, float lobeTexels) {
    const double alpha = roughness * roughness, width = ggxLobeHalfWidth(alpha);
    if (lobeTexels <= 0.0f || width <= 0.0) return mipSize;
    double q = 2.0 * lobeTexels / width;
    if (q >= double(mipSize)) return mipSize;
    // Any size works for the interpolation (seamless bilinear): a multiple of 8, the workgroup.
    std::uint32_t size = (static_cast<std::uint32_t>(std::ceil(q)) + 7u) / 8u * 8u;
    return std::min(mipSize, std::max(32u, size));
}

BakePlan planBake(const BakeSettings& s, std::uint32_t sourceWidth, std::uint32_t sourceHeight) {
    BakePlan p;
    if (s.cubeSize) {
        if (!std::has_single_bit(s.cubeSize)) throw std::invalid_argument("--cube-size must be a power of two");
        p.cubeSize = s.cubeSize;
    } else {
        // Nearest power of two to height / 2 (in log space), at least 8.
        double half = std::max(1.0, sourceHeight / 2.0);
        p.cubeSize = std::max(8u, 1u << static_cast<unsigned>(std::lround(std::log2(half))));
    }
    p.envMips = static_cast<std::uint32_t>(std::bit_width(p.cubeSize));
    if (s.mips) {
        p.prefilteredMips = std::min(s.mips, p.envMips);
    } else {
        std::uint32_t toSixteen = p.cubeSize >= 16 ? static_cast<std::uint32_t>(std::bit_width(p.cubeSize / 16)) : 1;
        p.prefilteredMips = std::min(std::max(toSixteen, 5u), p.envMips);
    }
    // Source texels per cube texel along one axis at a face centre: (2 / w) / (pi / H). Bilinear
    // subsamples at 1.5 per source texel (at least 2 x 2): 2048x1024 -> 512^2 takes 2 x 2 where 3 x 3
    // cost twice the time and changed no product's measured error by more than 0.02 %.
    double ratio = (2.0 / p.cubeSize) / (3.14159265358979 / std::max(1u, sourceHeight));
    p.subsamples = s.equirectSubsamples ? std::min(s.equirectSubsamples, 16u)
                                        : std::clamp(static_cast<std::uint32_t>(std::ceil(1.5 * ratio)), 2u, 16u);

    auto chain = [](std::uint64_t size, std::uint32_t mips) {
        std::uint64_t texels = 0;
        for (std::uint32_t m = 0; m < mips; ++m)
            texels += std::max<std::uint64_t>(1, size >> m) * std::max<std::uint64_t>(1, size >> m);
        return texels;
    };
    const std::uint64_t texel = 16;  // RGBA32F while baking
    std::uint64_t source = std::uint64_t(sourceWidth) * sourceHeight * texel;
    std::uint64_t env = chain(p.cubeSize, p.envMips) * 6 * texel;
    std::uint64_t pre = chain(p.cubeSize, p.prefilteredMips) * 6 * texel;
    std::uint64_t irr = std::uint64_t(s.irradianceSize) * s.irradianceSize * 6 * texel;
    // Peak, an upper bound of every step: the source and its staging buffer (upload) or its
    // readback (the error estimate); the environment and a second cube as large (the residual
    // without the bright texels while baking, or the buffer reading the whole environment chain
    // back when the products are written); the products.
    p.gpuBytes = 2 * source + 2 * env + pre + irr;
    return p;
}

SourcePlan planSource(const BakeSettings& s, std::uint32_t width, std::uint32_t height, std::uint32_t maxReduction,
                      std::uint64_t freeBytes) {
    SourcePlan p;
    auto reduce = [&](std::uint32_t cube) {
        const std::uint64_t target = std::max<std::uint64_t>(2ull * cube, kLargestUnreducedHeight);
        p.cubeSize = cube;
        p.reduction = 1;
        while (height / p.reduction > target && 2 * p.reduction <= maxReduction) p.reduction *= 2;
        p.width = width / p.reduction, p.height = height / p.reduction;
    };
    BakeSettings trial = s;
    reduce(planBake(s, width, height).cubeSize);
    if (s.cubeSize) return p;
    for (;;) {
        trial.cubeSize = p.cubeSize;
        if (p.cubeSize <= 8 || planBake(trial, p.width, p.height).gpuBytes <= freeBytes) return p;
        reduce(p.cubeSize / 2);
        p.budgetLimited = true;
    }
}

std::uint32_t largestLatLongHeight(const BakeSettings& s, std::uint64_t budgetBytes) {
    auto fits = [&](std::uint32_t h) { return planBake(s, 2 * h, h).gpuBytes <= budgetBytes; };
    if (!fits(1)) return 0;
    // gpuBytes grows with the height (the cube with it when automatic): bisect.
    std::uint32_t lo = 1, hi = 1u << 16;
    for (; fits(hi); hi *= 2) {
        lo = hi;
        if (hi >= (1u << 30)) return hi;  // a budget of exabytes
    }
    while (hi - lo > 1) {
        std::uint32_t mid = lo + (hi - lo) / 2;
        (fits(mid) ? lo : hi) = mid;
    }
    return lo;
}

}  // namespace heliograph::bake
