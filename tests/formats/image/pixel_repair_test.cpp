// NaN / Inf / negative repair: exact counts and the values that replace them.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "formats/image/latlong_loader.h"
#include "formats/image/image_writers.h"
#include "formats/image/pixel_repair.h"
#include "tests/formats/image/image_test_files.h"
#include "tests/support/test_paths.h"

namespace heliograph::image {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

TEST(PixelRepair, CountsAndReplacesEachKind) {
    FloatImage image = test::makeImage(4, 2, 4, [](int, int, int c) { return c == 3 ? 1.0f : 0.5f; });
    image.at(0, 0, 0) = kNaN;
    image.at(1, 0, 1) = kNaN;
    image.at(2, 0, 0) = kInf;
    image.at(3, 1, 0) = 7.0f;  // the largest finite red value: what +Inf in red becomes
    image.at(0, 1, 2) = -kInf;
    image.at(1, 1, 2) = -3.0f;
    image.at(2, 1, 1) = -1e-30f;
    image.at(3, 0, 3) = kNaN;  // alpha is outside the repaired channels: untouched, uncounted

    PixelRepairs r = repairPixels(image, 3);
    EXPECT_EQ(r.nan, 2u);
    EXPECT_EQ(r.posInf, 1u);
    EXPECT_EQ(r.negInf, 1u);
    EXPECT_EQ(r.negative, 2u);
    EXPECT_EQ(r.total(), 6u);

    EXPECT_EQ(image.at(0, 0, 0), 0.0f);
    EXPECT_EQ(image.at(1, 0, 1), 0.0f);
    EXPECT_EQ(image.at(2, 0, 0), 7.0f);
    EXPECT_EQ(image.at(0, 1, 2), 0.0f);
    EXPECT_EQ(image.at(1, 1, 2), 0.0f);
    EXPECT_EQ(image.at(2, 1, 1), 0.0f);
    EXPECT_TRUE(std::isnan(image.at(3, 0, 3)));
    EXPECT_EQ(image.at(1, 0, 0), 0.5f);  // good values are left exactly as they were
}

TEST(PixelRepair, PositiveInfinityUsesItsOwnChannelsMaximum) {
    FloatImage image = test::makeImage(2, 1, 3, [](int, int, int c) { return float(c + 1); });  // 1, 2, 3
    image.at(1, 0, 0) = kInf;
    image.at(1, 0, 1) = kInf;
    image.at(1, 0, 2) = kInf;
    PixelRepairs r = repairPixels(image, 3);
    EXPECT_EQ(r.posInf, 3u);
    EXPECT_EQ(image.at(1, 0, 0), 1.0f);
    EXPECT_EQ(image.at(1, 0, 1), 2.0f);
    EXPECT_EQ(image.at(1, 0, 2), 3.0f);
}

TEST(PixelRepair, InfinityInAChannelWithNoPositiveValueBecomesZero) {
    FloatImage image = test::makeImage(3, 1, 1, [](int x, int, int) { return x == 0 ? kInf : -2.0f; });
    PixelRepairs r = repairPixels(image, 1);
    EXPECT_EQ(r.posInf, 1u);
    EXPECT_EQ(r.negative, 2u);
    for (int x = 0; x < 3; ++x) EXPECT_EQ(image.at(x, 0, 0), 0.0f);
}

TEST(PixelRepair, NegativeZeroIsNotARepair) {
    FloatImage image = test::makeImage(2, 1, 3, [](int, int, int) { return -0.0f; });
    EXPECT_EQ(repairPixels(image, 3).total(), 0u);
}

TEST(PixelRepair, LoadLatLongRepairsAnExrAndCountsExactly) {
    const auto dir = heliograph::test::scratchDir();
    FloatImage rgb = test::makeImage(16, 8, 3, [](int x, int y, int c) { return 0.1f * (x + y + c); });
    rgb.at(0, 0, 0) = kNaN;
    rgb.at(5, 3, 2) = kNaN;
    rgb.at(9, 1, 1) = kNaN;
    rgb.at(15, 7, 0) = 1e6f;  // a sun: the largest finite red
    rgb.at(2, 2, 0) = kInf;
    rgb.at(3, 2, 0) = kInf;
    rgb.at(4, 4, 1) = -kInf;
    rgb.at(6, 6, 2) = -0.25f;
    writeExr(dir / "bad.exr", rgb);

    LatLongImage loaded = loadLatLong(dir / "bad.exr");
    EXPECT_EQ(loaded.repairs.nan, 3u);
    EXPECT_EQ(loaded.repairs.posInf, 2u);
    EXPECT_EQ(loaded.repairs.negInf, 1u);
    EXPECT_EQ(loaded.repairs.negative, 1u);
    const FloatImage& img = loaded.image;
    EXPECT_EQ(img.at(0, 0, 0), 0.0f);
    EXPECT_EQ(img.at(2, 2, 0), 1e6f);
    EXPECT_EQ(img.at(3, 2, 0), 1e6f);
    EXPECT_EQ(img.at(4, 4, 1), 0.0f);
    EXPECT_EQ(img.at(6, 6, 2), 0.0f);
    EXPECT_FLOAT_EQ(img.at(7, 1, 1), 0.1f * 9);
    for (std::size_t i = 0; i < img.pixels.size(); ++i) ASSERT_TRUE(std::isfinite(img.pixels[i])) << i;
}

}  // namespace
}  // namespace heliograph::image
