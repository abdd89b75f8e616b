// The split-sum LUT against ibl-methods.md's fp64 Gauss-Legendre table (height-correlated Smith,
// Schlick Fresnel, alpha = r^2) and against its closed forms.
#include "stages/bake/brdf_reference.h"
#include "tests/support/gpu_fixture.h"
#include "tests/support/test_paths.h"

#include <cmath>
#include <cstdio>
#include <vector>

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

// The fp64 reference itself against ibl-methods.md's independently computed table (1200^2 nodes;
// the table has 5 decimals).
TEST(BrdfLutReference, MatchesTheTable) {
    for (const auto& r : bake::kLutReference) {
        glm::dvec2 ab = bake::lutReferenceFp64(r.NoV, r.roughness);
        EXPECT_NEAR(ab.x, r.A, 1e-5) << "NoV " << r.NoV << " r " << r.roughness;
        EXPECT_NEAR(ab.y, r.B, 1e-5) << "NoV " << r.NoV << " r " << r.roughness;
    }
    // Closed forms: r = 0 gives A = 1 - (1 - NoV)^5, B = (1 - NoV)^5; r = 1 with F = 1 gives
    // A + B = 1 - mu ln(1 + 1/mu).
    for (double mu : {0.01, 0.2, 0.7, 1.0}) {
        glm::dvec2 smooth = bake::lutReferenceFp64(mu, 0.0);
        EXPECT_NEAR(smooth.y, std::pow(1 - mu, 5), 1e-9);
        EXPECT_NEAR(smooth.x + smooth.y, 1.0, 1e-9);
        glm::dvec2 rough = bake::lutReferenceFp64(mu, 1.0);
        EXPECT_NEAR(rough.x + rough.y, 1 - mu * std::log(1 + 1 / mu), 5e-6) << mu;
    }
}

// Texel centres of a LUT of `size`, on a 32 x 32 grid from edge to edge (1024 points).
std::vector<std::pair<std::uint32_t, std::uint32_t>> spreadTexels(std::uint32_t size) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> t;
    for (std::uint32_t j = 0; j < 32; ++j)
        for (std::uint32_t i = 0; i < 32; ++i) t.push_back({i * (size - 1) / 31, j * (size - 1) / 31});
    return t;
}

// The default LUT (quadrature, 512^2, 32^2 nodes) at 1024 texel centres over the whole square,
// the edges included, against the fp64 reference at the same (NdotV, roughness).
TEST_F(BrdfLut, DefaultMatchesTheFp64ReferenceOverTheWholeSquare) {
    bake::BakeSettings s;
    ASSERT_EQ(s.lutMethod, bake::LutMethod::Quadrature);
    bake::HostTexture h = baker().readback(*baker().bakeBrdfLut(s, nullptr));
    double worst = 0;
    std::pair<std::uint32_t, std::uint32_t> where{};
    for (auto [x, y] : spreadTexels(h.width)) {
        double NoV = (x + 0.5) / h.width, r = (y + 0.5) / h.width;
        glm::dvec2 ref = bake::lutReferenceFp64(NoV, r);
        const float* p = h.levels[0].data() + (std::size_t(y) * h.width + x) * 2;
        double e = std::max(std::abs(p[0] - ref.x), std::abs(p[1] - ref.y));
        if (!(e <= worst)) worst = e, where = {x, y};
    }
    std::printf("default LUT: worst |error| over 1024 texels %.2e at texel (%u, %u)\n", worst, where.first,
                where.second);
    EXPECT_LT(worst, 2e-3);
}

// Every LUT a setting can produce is finite at every texel: each size from 16 to 1024 with the
// default method (quadrature) and up to 512 with the seed's, at their default counts, and every
// sample count the report uses at 256^2 (the NaN texels of issue 22 sat where NdotV ~ 1 and
// roughness is small: dot(v, h) rounded above 1).
TEST_F(BrdfLut, EveryTexelOfEveryLutIsFinite) {
    struct Case {
        bake::LutMethod method;
        std::uint32_t size, samples;
    };
    std::vector<Case> cases;
    for (auto m : {bake::LutMethod::Quadrature, bake::LutMethod::Sampled}) {
        for (std::uint32_t size : {16u, 32u, 64u, 100u, 128u, 256u, 512u, 1000u, 1024u})
            if (m == bake::LutMethod::Quadrature || size <= 512)
                cases.push_back({m, size, bake::BakeSettings::defaultLutSamples(m)});
    }
    for (std::uint32_t n : {4u, 8u, 16u, 64u}) cases.push_back({bake::LutMethod::Quadrature, 256, n});
    for (std::uint32_t n : {4u, 64u, 256u, 4096u}) cases.push_back({bake::LutMethod::Sampled, 256, n});
    for (const Case& c : cases) {
        bake::BakeSettings s;
        s.lutMethod = c.method;
        s.lutSize = c.size;
        s.lutSamples = c.samples;
        bake::HostTexture h = baker().readback(*baker().bakeBrdfLut(s, nullptr));
        std::size_t bad = 0, outside = 0;
        for (float v : h.levels[0]) {
            bad += !std::isfinite(v);
            outside += !(v >= 0.0f && v <= 1.0f + 1e-3f);
        }
        EXPECT_EQ(bad, 0u) << (c.method == bake::LutMethod::Quadrature ? "quadrature" : "sampled") << " size "
                           << c.size << " samples " << c.samples;
        EXPECT_EQ(outside, bad) << "values outside [0, 1], size " << c.size << " samples " << c.samples;
    }
}

}  // namespace
}  // namespace heliograph::test
