// The coarse evaluation grid of the sampled prefilter mips (BakeSettings::lobeTexels): the GGX
// lobe's half width against the closed form of D, and the size rule's guarantees.
#include "stages/bake/bake_settings.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace heliograph::bake {
namespace {

// GGX D(theta_h) relative to its peak, straight from the definition (no shared code).
double ggxRelative(double alpha, double thetaH) {
    const double a2 = alpha * alpha, c = std::cos(thetaH);
    const double t = c * c * (a2 - 1.0) + 1.0;
    return (a2 * a2) / (t * t);  // D(theta) / D(0), D(0) = 1 / (pi a^2)
}

TEST(GgxLobeHalfWidth, DFallsToHalfItsPeakAtHalfTheWidth) {
    for (double alpha : {0.001, 0.01, 0.04, 0.16, 0.36, 0.6, 0.8}) {
        const double w = ggxLobeHalfWidth(alpha);
        ASSERT_GT(w, 0.0) << alpha;
        EXPECT_NEAR(ggxRelative(alpha, 0.5 * w), 0.5, 1e-9) << alpha;
        // For a narrow lobe the half width in l is about 2 x 0.644 alpha (tan^2 = (sqrt2 - 1) a^2).
        if (alpha <= 0.01) EXPECT_NEAR(w / alpha, 2.0 * std::sqrt(std::sqrt(2.0) - 1.0), 1e-3) << alpha;
    }
    EXPECT_EQ(ggxLobeHalfWidth(0.0), 0.0);
    // Where D never falls to half (sqrt2 a^2 >= 1) the lobe is the whole hemisphere.
    EXPECT_DOUBLE_EQ(ggxLobeHalfWidth(0.9), std::numbers::pi);
    EXPECT_DOUBLE_EQ(ggxLobeHalfWidth(1.0), std::numbers::pi);
}

TEST(SampledEvaluationSize, PutsTheRequestedTexelsAcrossTheLobeAndNeverExceedsTheMip) {
    for (std::uint32_t mipSize : {16u, 32u, 64u, 128u, 256u, 512u, 1024u}) {
        std::uint32_t previous = mipSize;
        for (double r = 0.05; r <= 1.0; r += 0.05) {
            for (float k : {1.5f, 2.0f, 3.0f}) {
                const std::uint32_t s = sampledEvaluationSize(r, mipSize, k);
                ASSERT_LE(s, mipSize);
                if (s == mipSize) continue;
                EXPECT_GE(s, 32u);
                EXPECT_EQ(s % 8u, 0u);
                // The face-centre texel (2 / s radians) fits k times across the half width.
                EXPECT_LE(2.0 / s * k, ggxLobeHalfWidth(r * r) * (1.0 + 1e-12)) << r << " " << k;
            }
            const std::uint32_t s = sampledEvaluationSize(r, mipSize, 2.0f);
            EXPECT_LE(s, previous) << "rougher lobes never need a finer grid";
            previous = s;
        }
        EXPECT_EQ(sampledEvaluationSize(0.2, mipSize, 0.0f), mipSize) << "0 turns it off";
        EXPECT_EQ(sampledEvaluationSize(0.0, mipSize, 2.0f), mipSize) << "a mirror has no lobe";
    }
    // The default on a 512^2 cube's mip 1 (r = 0.2): 80^2 instead of 256^2.
    EXPECT_EQ(sampledEvaluationSize(0.2, 256, 2.0f), 80u);
}

}  // namespace
}  // namespace heliograph::bake
