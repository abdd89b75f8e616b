// The split-sum LUT against ibl-methods.md's fp64 Gauss-Legendre table (height-correlated Smith,
// Schlick Fresnel, alpha = r^2) and against its closed forms.
#include "stages/bake/lut_cache.h"
#include "tests/support/gpu_fixture.h"
#include "tests/support/test_paths.h"

#include <cmath>
#include <cstdio>

namespace heliograph::test {
namespace {

struct Reference {
    double NoV, r, A, B;
};
// ibl-methods.md section 4, "HC-Smith A / B" columns.
constexpr Reference kTable[] = {
    {0.5, 0.0, 0.96875, 0.03125},   {0.5, 0.25, 0.95569, 0.03264}, {1.0, 0.5, 0.91579, 0.00003},
    {0.5, 0.5, 0.83492, 0.02235},   {0.25, 0.5, 0.75925, 0.08083}, {0.1, 0.5, 0.75193, 0.13969},
    {0.5, 0.75, 0.65469, 0.00848},  {1.0, 1.0, 0.30682, 0.00003},  {0.5, 1.0, 0.44771, 0.00299},
    {0.1, 1.0, 0.73634, 0.02387},   {0.01, 1.0, 0.91107, 0.04278},
};

// Bilinear lookup at (NoV, r) with texel centres at (i + 0.5) / size, clamped: how a sampler
// with CLAMP_TO_EDGE reads the LUT.
glm::dvec2 lookup(const bake::HostTexture& lut, double NoV, double r) {
    const double n = lut.width;
    double x = std::clamp(NoV * n - 0.5, 0.0, n - 1), y = std::clamp(r * n - 0.5, 0.0, n - 1);
    auto x0 = static_cast<std::uint32_t>(x), y0 = static_cast<std::uint32_t>(y);
    std::uint32_t x1 = std::min<std::uint32_t>(x0 + 1, lut.width - 1), y1 = std::min<std::uint32_t>(y0 + 1, lut.width - 1);
    double fx = x - x0, fy = y - y0;
    auto at = [&](std::uint32_t xx, std::uint32_t yy) {
        const float* p = lut.levels[0].data() + (std::size_t(yy) * lut.width + xx) * 2;
        return glm::dvec2(p[0], p[1]);
    };
    return glm::mix(glm::mix(at(x0, y0), at(x1, y0), fx), glm::mix(at(x0, y1), at(x1, y1), fx), fy);
}

class BrdfLut : public GpuTest {
protected:
    // Worst |error| over the table.
    double worstError(const bake::BakeSettings& s, const char* label) {
        auto lut = baker().bakeBrdfLut(s, nullptr);
        bake::HostTexture h = baker().readback(*lut);
        EXPECT_EQ(h.width, s.lutSize);
        EXPECT_EQ(h.channels, 2u);
        double worst = 0;
        for (const auto& ref : kTable) {
            glm::dvec2 ab = lookup(h, ref.NoV, ref.r);
            worst = std::max({worst, std::abs(ab.x - ref.A), std::abs(ab.y - ref.B)});
        }
        std::printf("%s: worst |error| over the 11 reference points %.2e\n", label, worst);
        return worst;
    }
};

TEST_F(BrdfLut, SeedSettingsMatchTheQuadratureTableWithin1e2) {
    bake::BakeSettings s = bake::BakeSettings::seed();  // 512^2, 1024 Hammersley samples
    EXPECT_LT(worstError(s, "sampled, 1024 samples"), 1e-2);
}

// At equal cost (32^2 = 1024 evaluations per texel) Gauss-Legendre beats Hammersley.
TEST_F(BrdfLut, QuadratureIsCloserAtEqualCost) {
    bake::BakeSettings s;
    s.lutMethod = bake::LutMethod::Quadrature;
    s.lutSamples = 32;
    EXPECT_LT(worstError(s, "quadrature, 32^2 nodes"), 5e-3);
}

// Closed form at roughness -> 0: A = 1 - (1 - NoV)^5, B = (1 - NoV)^5; the first LUT row
// (r = 0.5 / 512) is within fp16 resolution of it.
TEST_F(BrdfLut, SmoothRowMatchesTheClosedForm) {
    bake::BakeSettings s = bake::BakeSettings::seed();
    s.lutSamples = 64;  // a near-delta lobe: every sample agrees
    auto lut = baker().bakeBrdfLut(s, nullptr);
    bake::HostTexture h = baker().readback(*lut);
    for (std::uint32_t x = 0; x < h.width; x += 37) {
        double NoV = (x + 0.5) / h.width, f = std::pow(1.0 - NoV, 5.0);
        const float* p = h.levels[0].data() + x * 2;
        EXPECT_NEAR(p[0], 1.0 - f, 2e-3) << "NoV " << NoV << " got " << p[0] << ", " << p[1];
        EXPECT_NEAR(p[1], f, 2e-3) << "NoV " << NoV;
    }
}

TEST_F(BrdfLut, IsBakedOnceAndReusedFromTheCache) {
    auto cache = scratchDir();
    bake::BakeSettings s = bake::BakeSettings::seed();
    s.lutSize = 64;
    s.lutSamples = 128;
    bake::LutLookup first = bake::loadOrBakeLut(baker(), s, cache);
    EXPECT_FALSE(first.fromCache);
    bake::LutLookup second = bake::loadOrBakeLut(baker(), s, cache);
    EXPECT_TRUE(second.fromCache);
    EXPECT_EQ(first.key, second.key);
    bake::HostTexture a = baker().readback(*first.lut), b = baker().readback(*second.lut);
    EXPECT_EQ(a.levels[0], b.levels[0]);
    // Other parameters are another key.
    s.lutSamples = 256;
    EXPECT_NE(bake::lutKey(s), first.key);
    // A corrupted entry is detected and rebuilt, never used.
    s.lutSamples = 128;
    {
        std::FILE* f = std::fopen(first.file.c_str(), "r+b");
        ASSERT_NE(f, nullptr);
        std::fseek(f, -7, SEEK_END);
        std::fputc(0x5a, f);
        std::fclose(f);
    }
    bake::LutLookup third = bake::loadOrBakeLut(baker(), s, cache);
    EXPECT_FALSE(third.fromCache);
    EXPECT_EQ(baker().readback(*third.lut).levels[0], a.levels[0]);
    EXPECT_TRUE(bake::loadOrBakeLut(baker(), s, cache).fromCache);
}

}  // namespace
}  // namespace heliograph::test
