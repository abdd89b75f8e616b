// readLatLongReduced against an independent fp64 reduction of the same pixels: every output
// pixel, bad values repaired as loadLatLong repairs them, rows weighted by their solid angle.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "formats/image/image_writers.h"
#include "formats/image/latlong_loader.h"
#include "tests/formats/image/image_test_files.h"
#include "tests/support/test_paths.h"

namespace heliograph::image {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// Varied RGB values with every kind of bad value somewhere (several +Inf in one channel).
FloatImage testPixels(int width, int height) {
    FloatImage img = test::makeImage(width, height, 3, [](int x, int y, int c) {
        return 0.1f + float((x * 7 + y * 13 + c * 5) % 17) + (x == 5 && y == 3 ? 900.0f : 0.0f);
    });
    img.at(1, 1, 0) = std::nanf("");
    img.at(9, 2, 1) = kInf;
    img.at(10, 2, 1) = kInf;
    img.at(3, height - 1, 2) = -kInf;
    img.at(width - 1, 7, 0) = -2.0f;
    return img;
}

// repairPixels' rules, then the f x f box with rows weighted by cos t0 - cos t1.
std::vector<double> expectedReduction(const FloatImage& src, int f) {
    std::vector<double> maxFinite(3, 0.0);
    for (std::size_t i = 0; i < src.pixels.size(); ++i)
        if (std::isfinite(src.pixels[i])) maxFinite[i % 3] = std::max(maxFinite[i % 3], double(src.pixels[i]));
    auto repaired = [&](int x, int y, int c) {
        float v = src.at(x, y, c);
        if (std::isnan(v) || v == -kInf || v < 0) return 0.0;
        return v == kInf ? maxFinite[c] : double(v);
    };
    const int w = src.width / f, h = src.height / f;
    std::vector<double> out(std::size_t(w) * h * 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) {
                double sum = 0, wsum = 0;
                for (int j = 0; j < f; ++j) {
                    const int sy = y * f + j;
                    const double wj = std::cos(std::numbers::pi * sy / src.height) -
                                      std::cos(std::numbers::pi * (sy + 1) / src.height);
                    for (int i = 0; i < f; ++i) sum += wj * repaired(x * f + i, sy, c);
                    wsum += wj * f;
                }
                out[(std::size_t(y) * w + x) * 3 + c] = sum / wsum;
            }
    return out;
}

void expectReduction(const LatLongImage& got, const FloatImage& src, int f) {
    ASSERT_EQ(got.image.width, src.width / f);
    ASSERT_EQ(got.image.height, src.height / f);
    const std::vector<double> want = expectedReduction(src, f);
    for (int y = 0; y < got.image.height; ++y)
        for (int x = 0; x < got.image.width; ++x) {
            for (int c = 0; c < 3; ++c) {
                const double w = want[(std::size_t(y) * got.image.width + x) * 3 + c];
                ASSERT_NEAR(got.image.at(x, y, c), w, 1e-5 * std::max(1.0, w)) << x << "," << y << " c" << c;
            }
            ASSERT_EQ(got.image.at(x, y, 3), 1.0f);
        }
    // The counts are loadLatLong's: every bad float once.
    EXPECT_EQ(got.repairs.nan, 1u);
    EXPECT_EQ(got.repairs.posInf, 2u);
    EXPECT_EQ(got.repairs.negInf, 1u);
    EXPECT_EQ(got.repairs.negative, 1u);
}

TEST(LatLongReduce, ScanlineExrMatchesTheSolidAngleWeightedBox) {
    const auto dir = heliograph::test::scratchDir();
    const FloatImage src = testPixels(256, 128);
    writeExr(dir / "src.exr", src);
    for (int f : {2, 4, 8}) {
        SCOPED_TRACE(f);
        expectReduction(readLatLongReduced(openLatLong(dir / "src.exr"), std::uint32_t(f)), src, f);
    }
    // Factor 1 is the plain read.
    LatLongImage plain = loadLatLong(dir / "src.exr"), one = readLatLongReduced(openLatLong(dir / "src.exr"), 1);
    EXPECT_EQ(plain.image.pixels, one.image.pixels);
}

// A tiled file is read in bands of whole tiles (here 48 rows: 3 tiles of 16, not a multiple of
// the band a scanline file gets), an HDR through its own reader.
TEST(LatLongReduce, TiledExrAndHdrMatchTheirFullReads) {
    const auto dir = heliograph::test::scratchDir();
    const FloatImage src = testPixels(192, 96);
    {
        auto out = OIIO::ImageOutput::create("exr");
        ASSERT_TRUE(out);
        OIIO::ImageSpec spec(src.width, src.height, 3, OIIO::TypeDesc::FLOAT);
        spec.tile_width = spec.tile_height = 48;
        ASSERT_TRUE(out->open((dir / "tiled.exr").string(), spec));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, src.pixels.data()));
        ASSERT_TRUE(out->close());
    }
    LatLongFile tiled = openLatLong(dir / "tiled.exr");
    ASSERT_EQ(tiled.in.header().tileHeight, 48);
    expectReduction(readLatLongReduced(std::move(tiled), 4), src, 4);

    // RGBE quantises, so the reference is the full read of the same file, reduced here.
    FloatImage positive =
        test::makeImage(192, 96, 3, [](int x, int y, int c) { return 0.5f + float((x + 3 * y + c) % 11); });
    test::writeHdr(dir / "src.hdr", positive);
    LatLongImage full = loadLatLong(dir / "src.hdr");
    FloatImage rgb = test::makeImage(192, 96, 3, [&](int x, int y, int c) { return full.image.at(x, y, c); });
    LatLongImage reduced = readLatLongReduced(openLatLong(dir / "src.hdr"), 2);
    const std::vector<double> want = expectedReduction(rgb, 2);
    for (std::size_t i = 0; i < want.size(); ++i)
        ASSERT_NEAR(reduced.image.pixels[i / 3 * 4 + i % 3], want[i], 1e-5 * want[i]) << i;
    EXPECT_EQ(reduced.repairs.total(), 0u);
}

TEST(LatLongReduce, LimitIsTheLargestPowerOfTwoDividingBoth) {
    EXPECT_EQ(latLongReductionLimit({.width = 16384, .height = 8192}), 8192u);
    EXPECT_EQ(latLongReductionLimit({.width = 8000, .height = 4000}), 32u);
    EXPECT_EQ(latLongReductionLimit({.width = 16382, .height = 8191}), 1u);
}

}  // namespace
}  // namespace heliograph::image
