// Bright-texel extraction keeps the power budget exact: what the exact sum takes is exactly what
// the residual cube loses.
#include "stages/bake/cube_math.h"
#include "stages/bake/light_extraction.h"

#include <gtest/gtest.h>

namespace heliograph::bake {
namespace {

std::vector<float> cube(std::uint32_t size, float value) {
    std::vector<float> v(std::size_t(6) * size * size * 4, value);
    return v;
}

double power(const std::vector<float>& level, std::uint32_t size) {
    double p = 0;
    for (std::size_t i = 0; i < level.size() / 4; ++i)
        p += level[4 * i] * cubeTexelSolidAngle(i % size, (i / size) % size, size);
    return p;
}

TEST(BrightTexels, TakesTheBrightestFirstAndReportsTheirShareOfPower) {
    auto level = cube(8, 1.0f);
    auto set = [&](std::uint32_t face, std::uint32_t x, std::uint32_t y, float v) {
        float* p = &level[((std::size_t(face) * 8 + y) * 8 + x) * 4];
        p[0] = p[1] = p[2] = v;
    };
    set(2, 3, 3, 1000.0f);
    set(4, 1, 6, 500.0f);
    set(0, 0, 0, 1.5f);  // above the mean, below the threshold
    BrightTexels b = extractBrightTexels(level, 8, 8, 4.0);
    ASSERT_EQ(b.count(), 2u);
    EXPECT_EQ(b.table.size(), 16u);
    double lightPower = 1000.0 * cubeTexelSolidAngle(3, 3, 8) + 500.0 * cubeTexelSolidAngle(1, 6, 8);
    EXPECT_NEAR(b.energyFraction, lightPower / power(level, 8), 1e-6);
    EXPECT_EQ(extractBrightTexels(level, 8, 1, 4.0).count(), 1u);  // the cap keeps the most powerful
    EXPECT_FLOAT_EQ(extractBrightTexels(level, 8, 1, 4.0).table[4], 1000.0f);
    EXPECT_EQ(extractBrightTexels(cube(8, 1.0f), 8, 8, 4.0).count(), 0u);  // a uniform sky has no lights
}

TEST(BrightTexels, RemovingThemFromAFinerLevelRemovesExactlyTheirPower) {
    // A 16^2 level whose 8^2 parent holds one bright texel.
    auto fine = cube(16, 1.0f);
    for (std::uint32_t y = 6; y < 8; ++y)
        for (std::uint32_t x = 10; x < 12; ++x) {
            float* p = &fine[((std::size_t(5) * 16 + y) * 16 + x) * 4];
            p[0] = p[1] = p[2] = 800.0f;
        }
    auto coarse = cube(8, 1.0f);
    float* c = &coarse[((std::size_t(5) * 8 + 3) * 8 + 5) * 4];
    c[0] = c[1] = c[2] = 800.0f;
    BrightTexels b = extractBrightTexels(coarse, 8, 4, 4.0);
    ASSERT_EQ(b.count(), 1u);
    double before = power(fine, 16);
    removeBrightTexels(fine, 16, b);
    double removed = before - power(fine, 16);
    EXPECT_NEAR(removed, 800.0 * cubeTexelSolidAngle(5, 3, 8), 1e-9 * before);
}

}  // namespace
}  // namespace heliograph::bake
