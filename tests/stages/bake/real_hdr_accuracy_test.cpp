// Irradiance and two prefiltered mips of real HDRs against brute-force fp64 integration over
// every source pixel (tests/stages/bake/reference.h), at a few hundred texels each. Prints mean
// and max relative error; skipped when ../shared/assets is absent.
#include "formats/image/latlong_loader.h"
#include "stages/bake/cube_math.h"
#include "stages/bake/reference.h"
#include "tests/support/gpu_fixture.h"
#include "tests/support/test_paths.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <random>

namespace heliograph::test {
namespace {

using namespace bake::reference;

struct ErrorStats {
    double mean = 0, max = 0;
};

// `count` texels of `mip` spread over all faces (deterministic), compared with `reference(n)`.
template <typename Ref>
ErrorStats compare(const bake::HostTexture& cube, std::uint32_t mip, std::uint32_t count, Ref reference) {
    std::mt19937 rng(1234);
    const std::uint32_t size = cube.mipSize(mip);
    ErrorStats e;
    for (std::uint32_t i = 0; i < count; ++i) {
        std::uint32_t face = i % 6, x = rng() % size, y = rng() % size;
        glm::dvec3 n = bake::cubeDirection(face, (x + 0.5) / size, (y + 0.5) / size);
        const float* p = cube.texel(mip, face, x, y);
        double err = relativeError({p[0], p[1], p[2]}, reference(n));
        e.mean += err / count;
        e.max = std::max(e.max, err);
    }
    return e;
}

class RealHdrAccuracy : public GpuTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(RealHdrAccuracy, IrradianceAndPrefilteredMipsMatchBruteForceIntegration) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    auto path = assets / "hdri" / GetParam();
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
    image::LatLongImage img = image::loadLatLong(path);
    LatLong src{std::uint32_t(img.image.width), std::uint32_t(img.image.height), img.image.pixels};
    SourceIntegrator ref(src);

    bake::BakeSettings s;  // the defaults a user gets: 256^2 cube, 1024 GGX samples, exact 16^2 irradiance
    if (const char* t = std::getenv("HG_LIGHT_THRESHOLD")) s.lightThreshold = std::stof(t);
    if (const char* t = std::getenv("HG_LIGHT_MAX")) s.maxLightTexels = std::stoul(t);
    if (const char* t = std::getenv("HG_LIGHT_SIZE")) s.lightSourceSize = std::stoul(t);
    if (const char* t = std::getenv("HG_SAMPLES")) s.prefilterSamples = std::stoul(t);
    if (const char* t = std::getenv("HG_ROTATE")) s.rotatePerTexel = std::stoi(t) != 0;
    s.lutSize = 16;
    s.lutSamples = 8;
    auto lut = baker().bakeBrdfLut(s, nullptr);
    auto r = baker().bakeLatLong(src.rgba.data(), src.width, src.height, s, lut, path.string());
    std::printf("%s: %u bright texels carry %.1f%% of the power\n", GetParam(), r.brightTexels,
                100.0 * r.brightEnergyFraction);
    bake::HostTexture irr = baker().readback(*r.environment->irradiance);
    bake::HostTexture pre = baker().readback(*r.environment->prefiltered);
    const std::uint32_t mips = r.environment->prefiltered_mip_count;

    ErrorStats ei = compare(irr, 0, 200, [&](const glm::dvec3& n) { return ref.irradiance(n); });
    std::printf("%s irradiance:           mean %.4f  max %.4f\n", GetParam(), ei.mean, ei.max);
    EXPECT_LT(ei.mean, 0.01);
    EXPECT_LT(ei.max, 0.05);
    // Mips 1 and 2 (roughness 0.25 and 0.5) are importance sampled with their bright texels
    // summed exactly, mip 1 on a coarse cube interpolated to its size; the last (roughness 1) is
    // an exact sum. Issue 6's bounds: mean under 1 %, max under 5 %.
    for (std::uint32_t mip : {1u, 2u, mips - 1}) {
        double roughness = bake::mipRoughness(mip, mips);
        ErrorStats ep = compare(pre, mip, 120, [&](const glm::dvec3& n) { return ref.prefiltered(n, roughness); });
        std::printf("%s prefiltered mip %u (r %.2f): mean %.4f  max %.4f\n", GetParam(), mip, roughness, ep.mean, ep.max);
        EXPECT_LT(ep.mean, 0.01);
        EXPECT_LT(ep.max, 0.05);
    }
}

INSTANTIATE_TEST_SUITE_P(SharedHdris, RealHdrAccuracy,
                         ::testing::Values("studio_small_03_1k.hdr", "potsdamer_platz_1k.hdr"),
                         [](const auto& info) {
                             std::string n = info.param;
                             return n.substr(0, n.find('_'));
                         });

}  // namespace
}  // namespace heliograph::test
