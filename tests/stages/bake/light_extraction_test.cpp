// Bright-texel extraction keeps the power budget exact: what the exact sum takes is exactly what
// the residual cube loses.
#include "stages/bake/cube_math.h"
#include "stages/bake/light_extraction.h"

#include <algorithm>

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

TEST(BrightTexels, TheMaskFlagsExactlyTheExtractedTexels) {
    auto level = cube(8, 1.0f);
    for (std::size_t i : {std::size_t(5 * 64 + 3 * 8 + 5), std::size_t(0), std::size_t(2 * 64 + 63)}) {
        float* c = &level[i * 4];
        c[0] = c[1] = c[2] = 800.0f;
    }
    BrightTexels b = extractBrightTexels(level, 8, 2, 4.0);  // the two most powerful of three
    ASSERT_EQ(b.count(), 2u);
    std::vector<std::uint32_t> mask = extractionMask(b);
    ASSERT_EQ(mask.size(), 6u * 8 * 8);
    std::size_t flagged = 0;
    for (std::size_t i = 0; i < mask.size(); ++i) {
        flagged += mask[i];
        bool extracted = std::find(b.indices.begin(), b.indices.end(), std::uint32_t(i)) != b.indices.end();
        EXPECT_EQ(mask[i], extracted ? 1u : 0u) << i;
    }
    EXPECT_EQ(flagged, 2u);
}

}  // namespace
}  // namespace heliograph::bake
