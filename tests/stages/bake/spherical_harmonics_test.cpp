// SH9 irradiance against closed forms: a linear environment a + b.w has E/pi = a + (2/3) b.n
// exactly; a delta light rings negative without the window and not with it.
#include "stages/bake/cube_math.h"
#include "stages/bake/spherical_harmonics.h"

#include <gtest/gtest.h>

#include <functional>

namespace heliograph::bake {
namespace {

std::vector<float> cube(std::uint32_t size, const std::function<glm::dvec3(const glm::dvec3&)>& f) {
    std::vector<float> out(std::size_t(6) * size * size * 4, 1.0f);
    for (std::uint32_t face = 0; face < 6; ++face)
        for (std::uint32_t y = 0; y < size; ++y)
            for (std::uint32_t x = 0; x < size; ++x) {
                glm::dvec3 v = f(cubeDirection(face, (x + 0.5) / size, (y + 0.5) / size));
                float* p = &out[((std::size_t(face) * size + y) * size + x) * 4];
                p[0] = float(v.r), p[1] = float(v.g), p[2] = float(v.b);
            }
    return out;
}

TEST(SphericalHarmonics, LinearEnvironmentIsExact) {
    const glm::dvec3 a(1.0, 0.5, 2.0), b(0.3, -0.2, 0.6);
    Sh9 sh = projectSh9(cube(32, [&](const glm::dvec3& w) { return a + b * glm::dot(w, glm::normalize(glm::dvec3(1, 2, 3))); }), 32);
    EXPECT_EQ(deringingWindow(sh), (std::array<double, 3>{1, 1, 1}));  // nothing to dering
    for (const glm::dvec3 n : {glm::dvec3(1, 0, 0), glm::dvec3(0, -1, 0), glm::normalize(glm::dvec3(1, 2, 3))}) {
        glm::dvec3 want = a + b * (2.0 / 3.0) * glm::dot(n, glm::normalize(glm::dvec3(1, 2, 3)));
        glm::dvec3 got = irradianceSh9(sh, n);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 2e-3 * std::abs(want[c]) + 1e-4);
    }
}

TEST(SphericalHarmonics, TheWindowRemovesTheNegativeLobeOfASmallBrightSource) {
    const glm::dvec3 s = glm::normalize(glm::dvec3(0.2, 0.9, 0.1));
    Sh9 sh = projectSh9(cube(32, [&](const glm::dvec3& w) { return glm::dvec3(glm::dot(w, s) > 0.995 ? 1000.0 : 0.0); }), 32);
    // Unwindowed SH9 of a near-delta dips below zero opposite-ish to the source (-4% of the peak).
    double rawMin = 1e300;
    for (std::uint32_t face = 0; face < 6; ++face)
        for (std::uint32_t y = 0; y < 16; ++y)
            for (std::uint32_t x = 0; x < 16; ++x)
                rawMin = std::min(rawMin, irradianceSh9(sh, cubeDirection(face, (x + 0.5) / 16, (y + 0.5) / 16)).r);
    EXPECT_LT(rawMin, 0.0);
    auto w = deringingWindow(sh);
    EXPECT_LT(w[2], 1.0);
    for (float v : irradianceCubeSh9(sh, 16, w)) EXPECT_GE(v, 0.0f);
    EXPECT_GT(irradianceSh9(sh, s, w).r, 0.0);
}

}  // namespace
}  // namespace heliograph::bake
