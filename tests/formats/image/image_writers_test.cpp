// writeExr / writePng / readImage: exact round trips, the requested encoding, atomic writes.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>
#include <limits>

#include <OpenImageIO/imageio.h>

#include "formats/image/image_reader.h"
#include "formats/image/image_writers.h"
#include "pipeline/core/error.h"
#include "tests/formats/image/image_test_files.h"
#include "tests/support/test_paths.h"

namespace heliograph::image {
namespace {

// Only the destination may exist afterwards: no temporary sibling left behind.
void expectOnlyFile(const std::filesystem::path& dir, const std::filesystem::path& file) {
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        ++count;
        EXPECT_EQ(entry.path(), file);
    }
    EXPECT_EQ(count, 1);
}

TEST(ImageWriters, ExrRoundTripIsExactForEveryChannelCount) {
    const auto dir = heliograph::test::scratchDir();
    for (int channels = 1; channels <= 4; ++channels) {
        SCOPED_TRACE(channels);
        // Values past half range and below half precision: the file must be 32-bit float.
        FloatImage image = test::makeImage(37, 11, channels, [](int x, int y, int c) {
            return (x == 5 && y == 2) ? 3.5e6f : 1e-6f * float(x + 1) + 0.37f * float(y) - 0.5f * float(c);
        });
        image.at(0, 0, 0) = std::numeric_limits<float>::infinity();
        const auto path = dir / ("round" + std::to_string(channels) + ".exr");
        writeExr(path, image);
        FloatImage back = readImage(path);
        ASSERT_EQ(back.width, image.width);
        ASSERT_EQ(back.height, image.height);
        ASSERT_EQ(back.channels, image.channels);
        for (std::size_t i = 0; i < image.pixels.size(); ++i) ASSERT_EQ(back.pixels[i], image.pixels[i]) << i;
    }
}

TEST(ImageWriters, ExrIsFloatZipAndAtomic) {
    const auto dir = heliograph::test::scratchDir();
    const auto path = dir / "out.exr";
    writeExr(path, test::makeImage(8, 4, 4, [](int x, int, int) { return float(x); }));
    expectOnlyFile(dir, path);
    auto in = OIIO::ImageInput::open(path.string());
    ASSERT_TRUE(in);
    EXPECT_EQ(in->format_name(), std::string("openexr"));
    EXPECT_EQ(in->spec().format, OIIO::TypeDesc::FLOAT);
    EXPECT_EQ(in->spec().get_string_attribute("compression"), "zip");
    EXPECT_EQ(in->spec().channelnames, (std::vector<std::string>{"R", "G", "B", "A"}));
}

// Identical pixels give identical files whenever they are written: no write-time stamp (OpenEXR's
// DateTime) may reach the bytes, since outputs and cache entries are compared by content.
TEST(ImageWriters, ExrBytesDoNotDependOnWhenTheyWereWritten) {
    auto dir = heliograph::test::scratchDir();
    FloatImage img = test::makeImage(16, 8, 3, [](int x, int y, int c) { return float(x + 10 * y + 100 * c); });
    writeExr(dir / "a.exr", img);
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // DateTime has 1 s resolution
    writeExr(dir / "b.exr", img);
    EXPECT_EQ(test::readBytes(dir / "a.exr"), test::readBytes(dir / "b.exr"));
}

TEST(ImageWriters, FormatDoesNotDependOnTheExtension) {
    const auto dir = heliograph::test::scratchDir();
    writeExr(dir / "artifact.bin", test::makeImage(4, 2, 3, [](int, int, int) { return 1.0f; }));
    writePng(dir / "artifact.dat", std::vector<std::uint8_t>(4 * 2 * 3, 200), 4, 2, 3);
    EXPECT_EQ(test::readBytes(dir / "artifact.bin").substr(0, 4), std::string("\x76\x2f\x31\x01", 4));
    EXPECT_EQ(test::readBytes(dir / "artifact.dat").substr(1, 3), "PNG");
}

TEST(ImageWriters, PngRoundTripIsExact) {
    const auto dir = heliograph::test::scratchDir();
    for (int channels : {1, 2, 3, 4}) {
        SCOPED_TRACE(channels);
        const int w = 13, h = 7;
        std::vector<std::uint8_t> bytes(static_cast<std::size_t>(w) * h * channels);
        for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::uint8_t>(i * 37 + 11);
        const auto path = dir / ("img" + std::to_string(channels) + ".png");
        writePng(path, bytes, w, h, channels);
        FloatImage back = readImage(path);
        ASSERT_EQ(back.width, w);
        ASSERT_EQ(back.height, h);
        ASSERT_EQ(back.channels, channels);
        for (std::size_t i = 0; i < bytes.size(); ++i)
            ASSERT_EQ(std::lround(back.pixels[i] * 255.0f), bytes[i]) << i;
    }
}

TEST(ImageWriters, OverwritesAnExistingFile) {
    const auto dir = heliograph::test::scratchDir();
    const auto path = dir / "again.png";
    writePng(path, std::vector<std::uint8_t>(4, 0), 1, 1, 4);
    writePng(path, std::vector<std::uint8_t>(4, 255), 1, 1, 4);
    expectOnlyFile(dir, path);
    EXPECT_EQ(readImage(path).pixels[0], 1.0f);
}

TEST(ImageWriters, RejectsInconsistentBuffers) {
    const auto dir = heliograph::test::scratchDir();
    EXPECT_THROW(writePng(dir / "a.png", std::vector<std::uint8_t>(11), 2, 2, 3), std::invalid_argument);
    EXPECT_THROW(writePng(dir / "a.png", std::vector<std::uint8_t>(0), 0, 0, 3), std::invalid_argument);
    FloatImage bad = test::makeImage(2, 2, 3, [](int, int, int) { return 0.0f; });
    bad.pixels.pop_back();
    EXPECT_THROW(writeExr(dir / "a.exr", bad), std::invalid_argument);
    EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(ImageWriters, ReadImageRefusesTruncatedAndGarbageFiles) {
    const auto dir = heliograph::test::scratchDir();
    writeExr(dir / "cut.exr", test::makeImage(128, 64, 3, [](int x, int y, int) { return float(x * y); }));
    test::truncateFile(dir / "cut.exr", 0.5);
    EXPECT_THROW(readImage(dir / "cut.exr"), InputError);
    test::writeBytes(dir / "noise.exr", test::garbageBytes(1000, 9));
    EXPECT_THROW(readImage(dir / "noise.exr"), InputError);
}

}  // namespace
}  // namespace heliograph::image
