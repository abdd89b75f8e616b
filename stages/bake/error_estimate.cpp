#include "stages/bake/error_estimate.h"

#include "stages/bake/cube_math.h"

#include <cmath>
#include <numbers>
#include <random>

namespace heliograph::bake {

namespace {

struct Texel {
    std::uint32_t face, x, y;
};

// `count` fixed texels spread over the faces (the estimate is reproducible).
std::vector<Texel> fixedTexels(std::uint32_t size, std::uint32_t count, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::vector<Texel> t;
    for (std::uint32_t i = 0; i < count; ++i) {
        std::uint32_t face = i % 6, x = rng() % size, y = rng() % size;
        t.push_back({face, x, y});
    }
    return t;
}

}  // namespace

std::vector<std::array<std::uint32_t, 3>> horizonRingTexels(std::uint32_t size, const glm::dvec3& source,
                                                            std::uint32_t count) {
    // Around the source, per sector of azimuth, the texel whose centre is closest to the great
    // circle n.s = 0: the texels that see the source straddle their horizon.
    glm::dvec3 t = std::abs(source.y) < 0.9 ? glm::normalize(glm::cross(source, glm::dvec3(0, 1, 0)))
                                            : glm::normalize(glm::cross(source, glm::dvec3(1, 0, 0)));
    glm::dvec3 b = glm::cross(source, t);
    std::vector<double> best(count, 2.0);
    std::vector<std::array<std::uint32_t, 3>> pick(count);
    for (std::uint32_t face = 0; face < 6; ++face)
        for (std::uint32_t y = 0; y < size; ++y)
            for (std::uint32_t x = 0; x < size; ++x) {
                glm::dvec3 n = cubeDirection(face, (x + 0.5) / size, (y + 0.5) / size);
                double c = std::abs(glm::dot(n, source));
                if (c > 0.2) continue;
                double phi = std::atan2(glm::dot(n, b), glm::dot(n, t)) + std::numbers::pi;
                auto sector = std::min<std::uint32_t>(count - 1, std::uint32_t(phi / (2 * std::numbers::pi) * count));
                if (c < best[sector]) best[sector] = c, pick[sector] = {face, x, y};
            }
    std::vector<std::array<std::uint32_t, 3>> out;
    for (std::uint32_t k = 0; k < count; ++k)
        if (best[k] <= 1.0) out.push_back(pick[k]);
    return out;
}

namespace {

template <typename Ref>
ProductError measure(const HostTexture& cube, std::uint32_t mip, std::uint32_t count,
                     const std::vector<glm::vec3>& sources, std::uint32_t ringTexels, const BakeSettings& s, Ref ref) {
    ProductError e;
    e.mip = mip;
    const std::uint32_t size = cube.mipSize(mip);
    std::vector<Texel> texels = fixedTexels(size, count, 20261212u + mip);
    for (const glm::vec3& src : sources)
        for (auto [face, x, y] : horizonRingTexels(size, glm::dvec3(src), ringTexels)) texels.push_back({face, x, y});
    e.texels = std::uint32_t(texels.size());
    for (const Texel& t : texels) {
        glm::dvec3 n = cubeDirection(t.face, (t.x + 0.5) / size, (t.y + 0.5) / size);
        // The bake looked up the source at R(-angle) n and scaled it by the intensity.
        glm::dvec3 want = ref(rotateAboutUp(n, -s.rotateDegrees)) * double(s.intensity);
        const float* p = cube.texel(mip, t.face, t.x, t.y);
        double err = reference::relativeError({p[0], p[1], p[2]}, want);
        e.mean += err / texels.size();
        e.max = std::max(e.max, err);
    }
    return e;
}

}  // namespace

std::vector<ProductError> estimateErrors(const Baker& baker, const BakeResult& result, const BakeSettings& settings,
                                         const reference::LatLong& source, std::uint32_t texelsPerProduct,
                                         std::uint32_t maxReferenceWidth, std::uint32_t ringTexels) {
    std::uint32_t factor = 1;
    while (source.width / factor > maxReferenceWidth && source.height % (2 * factor) == 0) factor *= 2;
    reference::LatLong small = factor > 1 ? reference::downsample(source, factor) : source;
    // Where the kernel is not smooth (a texel's horizon, a narrow lobe's core) the reference sums
    // the full-resolution source (reference.h).
    reference::SourceIntegrator ref(small, factor > 1 ? &source : nullptr);
    std::vector<ProductError> out;
    const auto& sources = result.brightestDirections;
    HostTexture irr = baker.readback(*result.environment->irradiance);
    ProductError e = measure(irr, 0, texelsPerProduct, sources, ringTexels, settings,
                             [&](const glm::dvec3& n) { return ref.irradiance(n); });
    e.product = "irradiance";
    out.push_back(e);
    HostTexture pre = baker.readback(*result.environment->prefiltered, 1);  // mip 0 is not measured
    const std::uint32_t mips = result.environment->prefiltered_mip_count;
    for (std::uint32_t m = 1; m < mips; ++m) {
        double r = mipRoughness(m, mips);
        ProductError p = measure(pre, m, texelsPerProduct, sources, ringTexels, settings,
                                 [&](const glm::dvec3& n) { return ref.prefiltered(n, r); });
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
                              std::to_string(referenceWidth) +
                              " wide, at full resolution where a texel's horizon or a narrow lobe's core crosses it"},
            {"texels", "fixed texels per product plus, around each of the brightest sources, the texels whose "
                       "horizon passes through it"},
            {"products", items}};
}

}  // namespace heliograph::bake
