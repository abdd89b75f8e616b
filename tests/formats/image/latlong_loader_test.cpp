// loadLatLong on good inputs: values, orientation (row 0 = top), channel handling.
#include <gtest/gtest.h>

#include <cmath>

#include "formats/image/image_writers.h"
#include "formats/image/latlong_loader.h"
#include "tests/formats/image/image_test_files.h"
#include "tests/support/test_paths.h"

namespace heliograph::image {
namespace {

// RGBE keeps 8 mantissa bits per channel under a shared exponent: ~0.4% of the largest channel.
constexpr float kRgbeTolerance = 1.0f / 128.0f;

void expectRgba(const FloatImage& img, int x, int y, float r, float g, float b, float tolerance) {
    EXPECT_NEAR(img.at(x, y, 0), r, tolerance) << "at " << x << "," << y;
    EXPECT_NEAR(img.at(x, y, 1), g, tolerance) << "at " << x << "," << y;
    EXPECT_NEAR(img.at(x, y, 2), b, tolerance) << "at " << x << "," << y;
    EXPECT_EQ(img.at(x, y, 3), 1.0f) << "at " << x << "," << y;
}

// Radiance's "-Y 2 +X 4" means the first scanline in the file is the top of the image. Written
// by hand (widths below 8 are never run-length encoded) so the test does not just check that
// OpenImageIO agrees with itself.
TEST(LatLongLoader, HandWrittenHdrHasRowZeroAtTheTop) {
    const auto dir = heliograph::test::scratchDir();
    std::string bytes = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +X 4\n";
    for (int x = 0; x < 4; ++x) bytes += {char(128), char(32 * x), char(0), char(129)};  // (1, x/4, 0)
    for (int x = 0; x < 4; ++x) bytes += {char(0), char(0), char(128), char(130)};       // (0, 0, 2)
    test::writeBytes(dir / "tiny.hdr", bytes);

    LatLongImage loaded = loadLatLong(dir / "tiny.hdr");
    ASSERT_EQ(loaded.image.width, 4);
    ASSERT_EQ(loaded.image.height, 2);
    ASSERT_EQ(loaded.image.channels, 4);
    EXPECT_EQ(loaded.path, (dir / "tiny.hdr").string());
    for (int x = 0; x < 4; ++x) {
        expectRgba(loaded.image, x, 0, 1.0f, 0.25f * x, 0.0f, kRgbeTolerance);
        expectRgba(loaded.image, x, 1, 0.0f, 0.0f, 2.0f, 2 * kRgbeTolerance);
    }
    EXPECT_EQ(loaded.repairs.total(), 0u);
}

// The same pixels under the other Radiance orientations: "+Y" stores the bottom row first and
// "-X" stores each row right to left. OpenImageIO only reports these; the loader must apply them.
TEST(LatLongLoader, HdrOrientationHeadersAreApplied) {
    const auto dir = heliograph::test::scratchDir();
    auto pixel = [](int x, int y) {  // the displayed image: (1, x/4, 0) on top, (0, 0, 2) below
        return y == 0 ? std::string{char(128), char(32 * x), char(0), char(129)}
                      : std::string{char(0), char(0), char(128), char(130)};
    };
    std::string bottomUp = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n+Y 2 +X 4\n";
    for (int y : {1, 0})
        for (int x = 0; x < 4; ++x) bottomUp += pixel(x, y);
    std::string rightToLeft = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 -X 4\n";
    for (int y : {0, 1})
        for (int x : {3, 2, 1, 0}) rightToLeft += pixel(x, y);
    std::string both = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n+Y 2 -X 4\n";
    for (int y : {1, 0})
        for (int x : {3, 2, 1, 0}) both += pixel(x, y);

    for (const auto& [name, bytes] :
         {std::pair{"bottom-up.hdr", bottomUp}, std::pair{"right-to-left.hdr", rightToLeft},
          std::pair{"rotated.hdr", both}}) {
        SCOPED_TRACE(name);
        test::writeBytes(dir / name, bytes);
        LatLongImage loaded = loadLatLong(dir / name);
        ASSERT_EQ(loaded.image.width, 4);
        ASSERT_EQ(loaded.image.height, 2);
        for (int x = 0; x < 4; ++x) {
            expectRgba(loaded.image, x, 0, 1.0f, 0.25f * x, 0.0f, kRgbeTolerance);
            expectRgba(loaded.image, x, 1, 0.0f, 0.0f, 2.0f, 2 * kRgbeTolerance);
        }
    }
}

TEST(LatLongLoader, HdrWrittenByOpenImageIOLoadsWithItsValues) {
    const auto dir = heliograph::test::scratchDir();
    // 64 wide: run-length encoded scanlines. Brightness grows down the image and varies across,
    // so a flipped or transposed read cannot pass.
    FloatImage rgb = test::makeImage(64, 32, 3, [](int x, int y, int c) {
        return std::ldexp(1.0f + x / 64.0f, y / 4 - 2) * (c == 0 ? 1.0f : c == 1 ? 0.5f : 0.25f);
    });
    test::writeHdr(dir / "gradient.hdr", rgb);

    LatLongImage loaded = loadLatLong(dir / "gradient.hdr");
    ASSERT_EQ(loaded.image.width, 64);
    ASSERT_EQ(loaded.image.height, 32);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 64; ++x) {
            const float r = rgb.at(x, y, 0);
            expectRgba(loaded.image, x, y, r, rgb.at(x, y, 1), rgb.at(x, y, 2), r * kRgbeTolerance);
        }
    EXPECT_EQ(loaded.repairs.total(), 0u);
}

TEST(LatLongLoader, ExrKeepsFloatValuesExactly) {
    const auto dir = heliograph::test::scratchDir();
    FloatImage rgb = test::makeImage(
        32, 16, 3, [](int x, int y, int c) { return 1e-3f * x + 10.0f * y + c + 1e5f * (x == 3); });
    writeExr(dir / "env.exr", rgb);
    LatLongImage loaded = loadLatLong(dir / "env.exr");
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 32; ++x)
            expectRgba(loaded.image, x, y, rgb.at(x, y, 0), rgb.at(x, y, 1), rgb.at(x, y, 2), 0.0f);
}

TEST(LatLongLoader, GreyIsCopiedToRgb) {
    const auto dir = heliograph::test::scratchDir();
    FloatImage grey = test::makeImage(8, 4, 1, [](int x, int y, int) { return 0.5f * x + y; });
    grey.at(1, 1, 0) = -1.0f;  // counted once, not once per replicated channel
    writeExr(dir / "grey.exr", grey);
    LatLongImage loaded = loadLatLong(dir / "grey.exr");
    EXPECT_EQ(loaded.repairs.negative, 1u);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x) {
            const float v = (x == 1 && y == 1) ? 0.0f : 0.5f * x + y;
            expectRgba(loaded.image, x, y, v, v, v, 0.0f);
        }
}

TEST(LatLongLoader, AlphaInTheFileIsIgnored) {
    const auto dir = heliograph::test::scratchDir();
    FloatImage rgba =
        test::makeImage(8, 4, 4, [](int x, int, int c) { return c == 3 ? 0.0f : float(x + c); });
    rgba.at(2, 2, 3) = std::nanf("");  // nor repaired: it is never read
    writeExr(dir / "rgba.exr", rgba);
    LatLongImage loaded = loadLatLong(dir / "rgba.exr");
    EXPECT_EQ(loaded.repairs.total(), 0u);
    for (int x = 0; x < 8; ++x) expectRgba(loaded.image, x, 2, float(x), float(x + 1), float(x + 2), 0.0f);
}

// An 8-bit colour PNG holds sRGB-encoded values (HioImage reads a DomeLight's so): decoded with
// the sRGB curve, checked at its closed form (IEC 61966-2-1); 8-bit grey is taken as it is.
TEST(LatLongLoader, EightBitColourIsDecodedFromSrgb) {
    const auto dir = heliograph::test::scratchDir();
    const std::vector<std::uint8_t> rgb = {0, 10, 128, 239, 255, 64};
    writePng(dir / "srgb.png", rgb, 2, 1, 3);
    LatLongImage loaded = loadLatLong(dir / "srgb.png");
    auto decode = [](int byte) {
        const double v = byte / 255.0;
        return float(v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4));
    };
    expectRgba(loaded.image, 0, 0, decode(0), decode(10), decode(128), 1e-6f);
    expectRgba(loaded.image, 1, 0, decode(239), decode(255), decode(64), 1e-6f);
    EXPECT_NEAR(loaded.image.at(1, 0, 0), 0.8632f, 1e-4f);  // Storm's dome sky: 239 reads 220

    writePng(dir / "grey.png", {128, 255}, 2, 1, 1);
    LatLongImage grey = loadLatLong(dir / "grey.png");
    expectRgba(grey.image, 0, 0, 128 / 255.0f, 128 / 255.0f, 128 / 255.0f, 1e-6f);
}

}  // namespace
}  // namespace heliograph::image
