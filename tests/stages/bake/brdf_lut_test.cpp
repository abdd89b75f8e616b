// The split-sum LUT against ibl-methods.md's fp64 Gauss-Legendre table (height-correlated Smith,
// Schlick Fresnel, alpha = r^2) and against its closed forms.
#include "stages/bake/brdf_reference.h"
#include "stages/bake/lut_cache.h"
#include "tests/support/gpu_fixture.h"
#include "tests/support/test_paths.h"

#include <cmath>
#include <cstdio>

namespace heliograph::test {
namespace {

class BrdfLut : public GpuTest {
protected:
    // Worst |error| over the table.
    double worstError(const bake::BakeSettings& s, const char* label) {
        auto lut = baker().bakeBrdfLut(s, nullptr);
        bake::HostTexture h = baker().readback(*lut);
        EXPECT_EQ(h.width, s.lutSize);
        EXPECT_EQ(h.channels, 2u);
        double worst = bake::lutWorstError(h);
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
