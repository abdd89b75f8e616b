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

TEST(BrightTexels, TheMaskFlagsTheExtractedTexelsAndTheirNeighboursAcrossFaceEdges) {
    auto level = cube(8, 1.0f);
    // One texel inside face 5, and two at face corners (whose neighbours lie on other faces).
    const std::uint32_t inner = 5 * 64 + 3 * 8 + 5;
    for (std::size_t i : {std::size_t(inner), std::size_t(0), std::size_t(2 * 64 + 63)}) {
        float* c = &level[i * 4];
        c[0] = c[1] = c[2] = 800.0f;
    }
    BrightTexels b = extractBrightTexels(level, 8, 2, 4.0);  // the two most powerful of three
    ASSERT_EQ(b.count(), 2u);
    std::vector<std::uint32_t> mask = extractionMask(b);
    ASSERT_EQ(mask.size(), 6u * 8 * 8);
    // Two texels are neighbours when they share a corner of the cube's grid, on whichever face.
    auto corners = [](std::uint32_t i) {
        std::vector<glm::dvec3> c;
        for (int k = 0; k < 4; ++k)
            c.push_back(cubeDirection(i / 64, (i % 8 + (k & 1)) / 8.0, (i / 8 % 8 + (k >> 1)) / 8.0));
        return c;
    };
    auto neighbours = [&](std::uint32_t x, std::uint32_t y) {
        for (const auto& p : corners(x))
            for (const auto& q : corners(y))
                if (glm::length(p - q) < 1e-9) return true;
        return false;
    };
    std::size_t beside = 0;
    for (std::uint32_t i = 0; i < mask.size(); ++i) {
        bool extracted = std::find(b.indices.begin(), b.indices.end(), i) != b.indices.end();
        bool next = std::any_of(b.indices.begin(), b.indices.end(), [&](std::uint32_t e) { return neighbours(i, e); });
        EXPECT_EQ(mask[i], extracted ? 1u : next ? 2u : 0u) << i;
        beside += !extracted && next;
    }
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
            if (dx || dy) EXPECT_EQ(mask[inner + dy * 8 + dx], 2u);
    EXPECT_EQ(beside, 8u + 7u);  // a texel at a cube corner has 7 neighbours
}

}  // namespace
}  // namespace heliograph::bake
