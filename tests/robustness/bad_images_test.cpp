// `heliograph bake` on environment images it must refuse: truncated and corrupt .hdr and .exr,
// headers that declare more pixels than allowed, zero sizes, shapes that are not 2:1, files that
// are not images. Each refusal is one stderr line naming the file, exit status 2, and no output
// directory. The image is rejected before any Vulkan device is created, so these are fast.
#include "tests/robustness/bad_files.h"
#include "tests/robustness/refusal.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>

#include <functional>

namespace heliograph::robustness {
namespace {

namespace fs = std::filesystem;

struct BadImage {
    std::string name;
    // Writes the bad input into `dir` and returns its path.
    std::function<fs::path(const fs::path& dir)> make;
};

fs::path bytesFile(const fs::path& dir, const std::string& name, const std::string& bytes) {
    writeBytes(dir / name, bytes);
    return dir / name;
}

// A valid 64x32 EXR, as bytes, to corrupt.
std::string goodExr(const fs::path& dir) {
    writeExrImage(dir / "good.exr", 64, 32);
    std::string b = readBytes(dir / "good.exr");
    fs::remove(dir / "good.exr");
    return b;
}

std::string exrWithBox(const fs::path& dir, const std::string& attr, int x0, int y0, int x1, int y1) {
    std::string b = goodExr(dir);
    if (!setExrBox(b, attr, x0, y0, x1, y1)) ADD_FAILURE() << "no " << attr << " in the EXR header";
    return b;
}

std::vector<BadImage> badImages() {
    std::vector<BadImage> v;
    auto add = [&](std::string name, std::function<fs::path(const fs::path&)> make) {
        v.push_back({std::move(name), std::move(make)});
    };
    // --- files that are not images at all
    add("Missing", [](const fs::path& d) { return d / "missing.hdr"; });
    add("EmptyHdr", [](const fs::path& d) { return bytesFile(d, "empty.hdr", ""); });
    add("EmptyExr", [](const fs::path& d) { return bytesFile(d, "empty.exr", ""); });
    add("Directory", [](const fs::path& d) {
        fs::create_directories(d / "dir.hdr");
        return d / "dir.hdr";
    });
    add("TextNamedHdr", [](const fs::path& d) { return bytesFile(d, "text.hdr", "this is not an image\n"); });
    add("GarbageExr", [](const fs::path& d) { return bytesFile(d, "garbage.exr", garbage(4096, 7)); });
    add("GarbageHdr", [](const fs::path& d) { return bytesFile(d, "garbage.hdr", garbage(4096, 9)); });
    add("ExrMagicOnly", [](const fs::path& d) { return bytesFile(d, "magic.exr", std::string("\x76\x2f\x31\x01", 4)); });
    add("HdrMagicOnly", [](const fs::path& d) { return bytesFile(d, "magic.hdr", "#?RADIANCE\n"); });
    // --- truncated
    for (double f : {0.02, 0.3, 0.6, 0.98}) {
        std::string tag = std::to_string(static_cast<int>(f * 100));
        add("TruncatedHdr" + tag, [f, tag](const fs::path& d) {
            std::string b = hdrImage(128, 64);
            return bytesFile(d, "trunc" + tag + ".hdr", b.substr(0, static_cast<std::size_t>(b.size() * f)));
        });
        add("TruncatedExr" + tag, [f, tag](const fs::path& d) {
            std::string b = goodExr(d);
            return bytesFile(d, "trunc" + tag + ".exr", b.substr(0, static_cast<std::size_t>(b.size() * f)));
        });
    }
    add("HdrHeaderOnly", [](const fs::path& d) { return bytesFile(d, "header.hdr", hdrHeader(128, 64)); });
    add("HdrNoResolutionLine", [](const fs::path& d) {
        return bytesFile(d, "nores.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n");
    });
    add("HdrBadResolutionLine", [](const fs::path& d) {
        return bytesFile(d, "badres.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y abc +X def\n" + garbage(64, 1));
    });
    add("HdrNegativeSize", [](const fs::path& d) {
        return bytesFile(d, "negative.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y -32 +X -64\n" + garbage(64, 2));
    });
    add("HdrUnknownFormat", [](const fs::path& d) {
        return bytesFile(d, "xyze.hdr", "#?RADIANCE\nFORMAT=something_else\n\n-Y 32 +X 64\n" + garbage(8192, 3));
    });
    // --- corrupt run-length data: a run longer than the scanline, a scanline width mismatch
    add("HdrRunPastScanline", [](const fs::path& d) {
        std::string b = hdrHeader(64, 32);
        for (int y = 0; y < 32; ++y) b += std::string("\x02\x02\x00\x40", 4) + std::string("\xff\x01\xff\x01\xff\x01\xff\x01", 8);
        return bytesFile(d, "run.hdr", b);
    });
    add("HdrScanlineWidthMismatch", [](const fs::path& d) {
        std::string b = hdrHeader(64, 32);
        for (int y = 0; y < 32; ++y) b += std::string("\x02\x02\x00\x41", 4) + garbage(300, y + 1);
        return bytesFile(d, "width.hdr", b);
    });
    add("HdrGarbageBody", [](const fs::path& d) {
        return bytesFile(d, "body.hdr", hdrHeader(64, 32) + std::string("\x02\x02\x00\x40", 4) + garbage(2000, 4));
    });
    // --- sizes: more memory than allowed (refused from the header), zero
    add("HdrHugeDeclared", [](const fs::path& d) { return bytesFile(d, "huge.hdr", hdrHeader(131072, 65536) + garbage(4096, 5)); });
    add("HdrJustOverLimit", [](const fs::path& d) { return bytesFile(d, "over.hdr", hdrHeader(32768, 16384) + garbage(4096, 6)); });
    add("HdrZeroSize", [](const fs::path& d) { return bytesFile(d, "zero.hdr", hdrHeader(0, 0)); });
    add("HdrZeroHeight", [](const fs::path& d) { return bytesFile(d, "zeroh.hdr", hdrHeader(64, 0)); });
    add("ExrHugeDataWindow", [](const fs::path& d) {
        return bytesFile(d, "huge.exr", exrWithBox(d, "dataWindow", 0, 0, 99999, 49999));
    });
    add("ExrHugeConsistentHeader", [](const fs::path& d) {
        std::string b = goodExr(d);
        if (!growExrWindow(b, 100000, 50000)) ADD_FAILURE() << "cannot grow the EXR window";
        return bytesFile(d, "huge-consistent.exr", b);
    });
    add("ExrHugeBothWindows", [](const fs::path& d) {
        std::string b = exrWithBox(d, "dataWindow", 0, 0, 199999, 99999);
        setExrBox(b, "displayWindow", 0, 0, 199999, 99999);
        return bytesFile(d, "huge2.exr", b);
    });
    add("ExrInvertedDataWindow", [](const fs::path& d) {
        return bytesFile(d, "inverted.exr", exrWithBox(d, "dataWindow", 10, 10, 0, 0));
    });
    add("ExrExtremeDataWindow", [](const fs::path& d) {
        return bytesFile(d, "extreme.exr", exrWithBox(d, "dataWindow", -2147483647, -2147483647, 2147483646, 2147483646));
    });
    add("ExrShiftedDataWindow", [](const fs::path& d) {
        // Same size, moved: the line offset table no longer matches the window.
        return bytesFile(d, "shifted.exr", exrWithBox(d, "dataWindow", 1000000, 1000000, 1000063, 1000031));
    });
    // --- not 2:1
    add("ExrSquare", [](const fs::path& d) {
        writeExrImage(d / "square.exr", 64, 64);
        return d / "square.exr";
    });
    add("ExrOneToTwo", [](const fs::path& d) {
        writeExrImage(d / "tall.exr", 32, 64);
        return d / "tall.exr";
    });
    add("HdrThreeToOne", [](const fs::path& d) { return bytesFile(d, "wide.hdr", hdrImage(96, 32)); });
    add("HdrOddTwoToOne", [](const fs::path& d) { return bytesFile(d, "odd.hdr", hdrImage(65, 32)); });
    // --- corrupt EXR bodies: flipped bytes in the line offset table and in the compressed data
    add("ExrCorruptOffsets", [](const fs::path& d) {
        std::string b = goodExr(d);
        // Every chunk offset points far past the end of the file.
        std::size_t table = exrHeaderEnd(b);
        for (std::size_t i = table; i < table + 8 * 4 && i < b.size(); ++i) b[i] = '\x7f';
        return bytesFile(d, "offsets.exr", b);
    });
    add("ExrCorruptData", [](const fs::path& d) {
        std::string b = goodExr(d);
        std::string noise = garbage(b.size() / 2, 11);
        b.replace(b.size() / 2, b.size() - b.size() / 2, noise.substr(0, b.size() - b.size() / 2));
        return bytesFile(d, "data.exr", b);
    });
    add("ExrHeaderGarbage", [](const fs::path& d) {
        std::string b = goodExr(d);
        std::string noise = garbage(200, 12);
        b.replace(8, 200, noise);
        return bytesFile(d, "header.exr", b);
    });
    return v;
}

void PrintTo(const BadImage& b, std::ostream* os) { *os << b.name; }

class BadImageTest : public ::testing::TestWithParam<BadImage> {};

TEST_P(BadImageTest, BakeRefusesWithOneLine) {
    const fs::path dir = test::scratchDir();
    const fs::path image = GetParam().make(dir);
    expectBakeRefuses(image);
}

INSTANTIATE_TEST_SUITE_P(Robustness, BadImageTest, ::testing::ValuesIn(badImages()),
                         [](const auto& info) { return info.param.name; });

// A header that claims more pixels than allowed is refused from the header: the bake runs under an
// address-space cap far below what the pixels would need, and still exits 2, not with bad_alloc.
TEST(BadImage, OversizedHeaderRefusedBeforeAllocating) {
    const fs::path dir = test::scratchDir();
    const fs::path image = bytesFile(dir, "huge.hdr", hdrHeader(65536, 32768) + garbage(4096, 13));
    RunResult r = runHeliograph({"bake", image.string(), "-o", (dir / "out").string()}, std::chrono::seconds(60),
                                std::uint64_t(3) << 30);
    Diagnostic d = expectRefusal(r, image);
    EXPECT_FALSE(fs::exists(dir / "out"));
    EXPECT_NE(d.message.find("65536x32768"), std::string::npos) << d.message;
}

// The same for OpenEXR: a self-consistent header (offset table and all) declaring 100000x50000.
TEST(BadImage, OversizedExrRefusedBeforeAllocating) {
    const fs::path dir = test::scratchDir();
    writeExrImage(dir / "good.exr", 64, 32);
    std::string b = readBytes(dir / "good.exr");
    ASSERT_TRUE(growExrWindow(b, 100000, 50000));
    const fs::path image = bytesFile(dir, "huge.exr", b);
    RunResult r = runHeliograph({"bake", image.string(), "-o", (dir / "out").string()}, std::chrono::seconds(60),
                                std::uint64_t(3) << 30);
    Diagnostic d = expectRefusal(r, image);
    EXPECT_FALSE(fs::exists(dir / "out"));
    EXPECT_NE(d.message.find("100000x50000"), std::string::npos) << d.message;
}

// A refused bake leaves an existing output directory exactly as it was.
TEST(BadImage, ExistingOutputIsUntouched) {
    const fs::path dir = test::scratchDir();
    const fs::path out = dir / "out";
    fs::create_directories(out);
    // An earlier bake's manifest (ours to replace), so the refusal is the image's.
    const std::string previous = "{\"heliograph\": \"0\", \"kind\": \"environment\", \"previous\": true}\n";
    writeBytes(out / "environment.json", previous);
    const fs::path image = bytesFile(dir, "trunc.hdr", hdrImage(128, 64).substr(0, 3000));
    RunResult r = runHeliograph({"bake", image.string(), "-o", out.string()});
    expectRefusal(r, image);
    std::vector<fs::path> left;
    for (const auto& e : fs::directory_iterator(out)) left.push_back(e.path().filename());
    ASSERT_EQ(left.size(), 1u);
    EXPECT_EQ(readBytes(out / "environment.json"), previous);
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_TRUE(e.path() == out || e.path() == image) << "left behind: " << e.path();
}

}  // namespace
}  // namespace heliograph::robustness
