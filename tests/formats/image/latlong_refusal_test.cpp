// loadLatLong refuses what it cannot use, always with one InputError line naming the file, and
// refuses from the header alone when the header is what is wrong.
#include <gtest/gtest.h>

#include <string>

#include "formats/image/image_writers.h"
#include "formats/image/latlong_loader.h"
#include "pipeline/core/error.h"
#include "tests/formats/image/image_test_files.h"
#include "tests/support/test_paths.h"

namespace heliograph::image {
namespace {

// Loads `path`, expects an InputError, and returns its message after checking the common
// promises: it names the file and is a single line.
std::string refusal(const std::filesystem::path& path, const LoadLimits& limits = {}) {
    try {
        loadLatLong(path, limits);
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(path.string()), std::string::npos) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
        EXPECT_EQ(e.where().file, path.string());
        return what;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "not an InputError: " << e.what();
        return {};
    }
    ADD_FAILURE() << path << " was accepted";
    return {};
}

FloatImage smoothRgb(int width, int height) {
    return test::makeImage(width, height, 3,
                           [](int x, int y, int c) { return 0.25f + 0.01f * (x + 2 * y + c); });
}

TEST(LatLongRefusal, MissingFile) {
    const auto dir = heliograph::test::scratchDir();
    refusal(dir / "nothing-here.hdr");
}

TEST(LatLongRefusal, NotTwoToOne) {
    const auto dir = heliograph::test::scratchDir();
    writeExr(dir / "wide.exr", smoothRgb(1000, 600));
    EXPECT_NE(refusal(dir / "wide.exr").find("lat-long images must be 2:1, this one is 1000x600"),
              std::string::npos);
    writeExr(dir / "square.exr", smoothRgb(64, 64));
    EXPECT_NE(refusal(dir / "square.exr").find("64x64"), std::string::npos);
}

TEST(LatLongRefusal, ZeroSizeHeader) {
    const auto dir = heliograph::test::scratchDir();
    test::writeBytes(dir / "empty.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 0 +X 0\n");
    refusal(dir / "empty.hdr");
}

TEST(LatLongRefusal, EmptyFile) {
    const auto dir = heliograph::test::scratchDir();
    test::writeBytes(dir / "zero-bytes.exr", "");
    refusal(dir / "zero-bytes.exr");
}

// "+X 4 -Y 2" stores columns, not rows: a transposed image, which the loader does not handle.
TEST(LatLongRefusal, TransposedHdr) {
    const auto dir = heliograph::test::scratchDir();
    test::writeBytes(dir / "transposed.hdr",
                     "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n+X 4 -Y 2\n" + test::garbageBytes(32, 5));
    EXPECT_NE(refusal(dir / "transposed.hdr").find("orientation"), std::string::npos);
}

TEST(LatLongRefusal, OverTheConfiguredLimit) {
    const auto dir = heliograph::test::scratchDir();
    writeExr(dir / "env.exr", smoothRgb(64, 32));
    LoadLimits limits;
    limits.maxPixels = 1000;
    const std::string what = refusal(dir / "env.exr", limits);
    EXPECT_NE(what.find("needs"), std::string::npos) << what;
    EXPECT_NE(what.find("limit"), std::string::npos) << what;
}

// A 100000x50000 header followed by a few bytes: refused from the header, long before the
// 76 GiB of RGBA float it declares could be allocated.
TEST(LatLongRefusal, HugeHeaderIsRefusedBeforeAllocating) {
    const auto dir = heliograph::test::scratchDir();
    test::writeBytes(dir / "huge.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 50000 +X 100000\n" +
                                           test::garbageBytes(64, 7));
    const std::string what = refusal(dir / "huge.hdr");
    EXPECT_NE(what.find("100000x50000"), std::string::npos) << what;
    EXPECT_NE(what.find("MiB"), std::string::npos) << what;
}

TEST(LatLongRefusal, TruncatedHdr) {
    const auto dir = heliograph::test::scratchDir();
    test::writeHdr(dir / "cut.hdr", smoothRgb(256, 128));
    test::truncateFile(dir / "cut.hdr", 0.5);
    refusal(dir / "cut.hdr");
}

TEST(LatLongRefusal, TruncatedHdrJustAfterTheHeader) {
    const auto dir = heliograph::test::scratchDir();
    test::writeHdr(dir / "cut.hdr", smoothRgb(256, 128));
    const std::string bytes = test::readBytes(dir / "cut.hdr");
    const auto headerEnd = bytes.find("+X 256\n");
    ASSERT_NE(headerEnd, std::string::npos);
    test::writeBytes(dir / "cut.hdr", bytes.substr(0, headerEnd + 7 + 10));
    refusal(dir / "cut.hdr");
}

TEST(LatLongRefusal, TruncatedExr) {
    const auto dir = heliograph::test::scratchDir();
    writeExr(dir / "cut.exr", smoothRgb(256, 128));
    for (double fraction : {0.9, 0.5, 0.1}) {
        writeExr(dir / "cut.exr", smoothRgb(256, 128));
        test::truncateFile(dir / "cut.exr", fraction);
        SCOPED_TRACE(fraction);
        refusal(dir / "cut.exr");
    }
}

TEST(LatLongRefusal, GarbageBytes) {
    const auto dir = heliograph::test::scratchDir();
    test::writeBytes(dir / "noise.hdr", test::garbageBytes(4096, 1));
    refusal(dir / "noise.hdr");
    test::writeBytes(dir / "noise.exr", test::garbageBytes(4096, 2));
    refusal(dir / "noise.exr");
    test::writeBytes(dir / "noise.png", test::garbageBytes(4096, 3));
    refusal(dir / "noise.png");
    // A real EXR magic number in front of noise: the header parser must refuse, not the sniffer.
    test::writeBytes(dir / "magic.exr",
                     std::string("\x76\x2f\x31\x01\x02\x00\x00\x00", 8) + test::garbageBytes(4096, 4));
    refusal(dir / "magic.exr");
}

}  // namespace
}  // namespace heliograph::image
