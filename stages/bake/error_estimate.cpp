#include "stages/bake/error_estimate.h"

#include "stages/bake/cube_math.h"

#include <random>

namespace heliograph::bake {

namespace {

template <typename Ref>
ProductError measure(const HostTexture& cube, std::uint32_t mip, std::uint32_t count, const BakeSettings& s, Ref ref) {
    ProductError e;
    e.mip = mip;
    e.texels = count;
    std::mt19937 rng(20261212u + mip);  // fixed texels: the estimate is reproducible
    const std::uint32_t size = cube.mipSize(mip);
    for (std::uint32_t i = 0; i < count; ++i) {
        std::uint32_t face = i % 6, x = rng() % size, y = rng() % size;
        glm::dvec3 n = cubeDirection(face, (x + 0.5) / size, (y + 0.5) / size);
        // The bake looked up the source at R(-angle) n and scaled it by the intensity.
        glm::dvec3 want = ref(rotateAboutUp(n, -s.rotateDegrees)) * double(s.intensity);
        const float* p = cube.texel(mip, face, x, y);
        double err = reference::relativeError({p[0], p[1], p[2]}, want);
        e.mean += err / count;
        e.max = std::max(e.max, err);
    }
    return e;
}

}  // namespace

std::vector<ProductError> estimateErrors(const Baker& baker, const BakeResult& result, const BakeSettings& settings,
                                         const reference::LatLong& source, std::uint32_t texelsPerProduct,
                                         std::uint32_t maxReferenceWidth) {
    std::uint32_t factor = 1;
    while (source.width / factor > maxReferenceWidth && source.height % (2 * factor) == 0) factor *= 2;
    reference::LatLong small = factor > 1 ? reference::downsample(source, factor) : source;
    reference::SourceIntegrator ref(small);
    std::vector<ProductError> out;
    HostTexture irr = baker.readback(*result.environment->irradiance);
    ProductError e = measure(irr, 0, texelsPerProduct, settings, [&](const glm::dvec3& n) { return ref.irradiance(n); });
    e.product = "irradiance";
    out.push_back(e);
    HostTexture pre = baker.readback(*result.environment->prefiltered);
    const std::uint32_t mips = result.environment->prefiltered_mip_count;
    for (std::uint32_t m = 1; m < mips; ++m) {
        double r = mipRoughness(m, mips);
        ProductError p = measure(pre, m, texelsPerProduct, settings, [&](const glm::dvec3& n) { return ref.prefiltered(n, r); });
        p.product = "prefiltered";
        p.roughness = r;
        out.push_back(p);
    }
    return out;
}

nlohmann::json errorsJson(const std::vector<ProductError>& errors, std::uint32_t referenceWidth) {
    nlohmann::json items = nlohmann::json::array();
    for (const auto& e : errors)
        items.push_back({{"product", e.product}, {"mip", e.mip}, {"roughness", e.roughness},
                         {"mean_relative", e.mean}, {"max_relative", e.max}, {"texels", e.texels}});
    return {{"reference", "fp64 sum over every pixel of the source lat-long, box-downsampled to at most " +
                              std::to_string(referenceWidth) + " wide"},
            {"products", items}};
}

}  // namespace heliograph::bake
