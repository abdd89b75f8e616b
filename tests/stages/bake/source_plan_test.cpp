// planSource: the cube size an automatic bake picks to fit the device budget, and the host
// reduction that follows it. Small budgets stand in for small devices (no large file needed).
#include <gtest/gtest.h>

#include "stages/bake/bake_settings.h"

namespace heliograph::bake {
namespace {

constexpr std::uint64_t kMiB = 1048576;
constexpr std::uint64_t kLavapipeBudget = 2048 * kMiB / 10 * 9;  // TexturePool: 90 % of the heap

std::uint64_t bytesAt(std::uint32_t cube, const SourcePlan& p) {
    BakeSettings s;
    s.cubeSize = cube;
    return planBake(s, p.width, p.height).gpuBytes;
}

std::uint32_t limitOf(std::uint32_t width, std::uint32_t height) {
    std::uint32_t f = 1;
    while (height % (2 * f) == 0 && width % (2 * f) == 0) f *= 2;
    return f;
}

TEST(SourcePlan, LargeInputsFitLavapipeByDefault) {
    struct Case {
        std::uint32_t width, cube, reduction;
        bool limited;
    };
    // Up to 4096x2048 nothing changes; 8k and 16k would need a 2048 / 4096 cube and ~2.6 / 10 GiB.
    for (Case c : {Case{1024, 256, 1, false}, Case{2048, 512, 1, false}, Case{4096, 1024, 1, false},
                   Case{8192, 1024, 2, true}, Case{16384, 1024, 4, true}}) {
        SCOPED_TRACE(c.width);
        SourcePlan p = planSource(BakeSettings{}, c.width, c.width / 2, limitOf(c.width, c.width / 2), kLavapipeBudget);
        EXPECT_EQ(p.cubeSize, c.cube);
        EXPECT_EQ(p.reduction, c.reduction);
        EXPECT_EQ(p.budgetLimited, c.limited);
        EXPECT_EQ(p.width, c.width / c.reduction);
        EXPECT_EQ(p.height, c.width / 2 / c.reduction);
        EXPECT_LE(bytesAt(p.cubeSize, p), kLavapipeBudget);
    }
}

// Over sizes and budgets: the plan fits, the next cube up does not (with its own reduction), and
// the source is reduced by the smallest power of two that brings it to twice the cube or
// kLargestUnreducedHeight, whichever is taller.
TEST(SourcePlan, TheCubeIsTheLargestThatFitsTheBudget) {
    for (std::uint64_t budget : {24 * kMiB, 100 * kMiB, 400 * kMiB, kLavapipeBudget})
        for (std::uint32_t width : {512u, 1000u, 2048u, 6000u, 8192u, 12288u, 16384u}) {
            SCOPED_TRACE(testing::Message() << width << " wide, budget " << budget / kMiB << " MiB");
            const std::uint32_t height = width / 2, limit = limitOf(width, height);
            const std::uint32_t autoCube = planBake(BakeSettings{}, width, height).cubeSize;
            SourcePlan p = planSource(BakeSettings{}, width, height, limit, budget);
            ASSERT_LE(p.cubeSize, autoCube);
            EXPECT_EQ(p.budgetLimited, p.cubeSize < autoCube);
            if (p.cubeSize > 8) EXPECT_LE(bytesAt(p.cubeSize, p), budget);
            if (p.cubeSize < autoCube) {
                BakeSettings bigger;
                bigger.cubeSize = 2 * p.cubeSize;
                SourcePlan up = planSource(bigger, width, height, limit, budget);
                EXPECT_GT(bytesAt(up.cubeSize, up), budget);
            }
            const std::uint32_t floor = std::max(2 * p.cubeSize, kLargestUnreducedHeight);
            EXPECT_EQ(height % p.reduction, 0u);
            EXPECT_TRUE(p.height <= floor || p.reduction == limit) << p.height;  // reduced enough
            EXPECT_TRUE(2 * p.height > floor || p.reduction == 1) << p.height;   // and no more
        }
}

TEST(SourcePlan, AnExplicitCubeSizeIsKeptAndSetsTheReduction) {
    BakeSettings s;
    s.cubeSize = 256;
    SourcePlan p = planSource(s, 8192, 4096, limitOf(8192, 4096), 1 * kMiB);
    EXPECT_EQ(p.cubeSize, 256u);
    EXPECT_FALSE(p.budgetLimited);
    EXPECT_EQ(p.reduction, 2u);  // to 2048 rows, never below
    s.cubeSize = 2048;
    p = planSource(s, 16384, 8192, limitOf(16384, 8192), kLavapipeBudget);
    EXPECT_EQ(p.reduction, 2u);
    // An odd height cannot be reduced at all.
    p = planSource(BakeSettings{}, 16382, 8191, 1, kLavapipeBudget);
    EXPECT_EQ(p.reduction, 1u);
}

}  // namespace
}  // namespace heliograph::bake
