// Videos are encoded through the loader (the dlopen'ed module, as the binary does) and decoded
// back with libavformat. Expected error of each codec against the source frames (PSNR over R, G,
// B of every pixel of every frame, and the mean absolute error in 8-bit codes):
//   mp4  H.264 CRF 18, 4:2:0:         PSNR >= 35 dB, mean |error| <= 1.5 codes (measured 37.1, 1.29)
//   webm VP9 CRF 31, 4:2:0:           PSNR >= 34 dB, mean |error| <= 2.5 codes (measured 36.3, 1.76)
//   gif  256 colours + ordered dither: PSNR >= 32 dB, mean |error| <= 3 codes   (measured 37.6, 2.15)
// 4:2:0 halves the chroma resolution, so the test frames are smooth (as renders mostly are) with
// one moving disc whose saturated edge carries most of the subsampling's error; in 96 x 64 frames
// that edge is a large share of the pixels, so these bounds are lower than a 512^2 render's.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "formats/video/video_loader.h"
#include "tests/support/test_paths.h"

namespace heliograph::video {
namespace {
namespace fs = std::filesystem;

// Frame i of n: a gradient background and a disc that goes once round the frame.
std::vector<std::uint8_t> testFrame(std::uint32_t w, std::uint32_t h, std::uint32_t i, std::uint32_t n) {
    std::vector<std::uint8_t> rgba(std::size_t(w) * h * 4);
    const double a = 2.0 * M_PI * i / n;
    const double cx = w * (0.5 + 0.3 * std::cos(a)), cy = h * (0.5 + 0.3 * std::sin(a)), r = 0.18 * std::min(w, h);
    for (std::uint32_t y = 0; y < h; ++y)
        for (std::uint32_t x = 0; x < w; ++x) {
            std::uint8_t* p = &rgba[(std::size_t(y) * w + x) * 4];
            const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
            const double t = std::clamp(r + 0.5 - d, 0.0, 1.0);  // one pixel of anti-aliasing
            const double bg[3] = {40 + 150.0 * x / w, 60 + 100.0 * y / h, 120.0};
            const double fg[3] = {230, 200, 60};
            for (int c = 0; c < 3; ++c) p[c] = std::uint8_t(std::lround(bg[c] * (1 - t) + fg[c] * t));
            p[3] = 255;
        }
    return rgba;
}

struct Error {
    double psnr = 0, meanAbs = 0;
};

Error compare(const std::vector<std::vector<std::uint8_t>>& decoded, std::uint32_t w, std::uint32_t h,
              std::uint32_t n) {
    double se = 0, ae = 0, count = 0;
    for (std::uint32_t i = 0; i < n; ++i) {
        auto src = testFrame(w, h, i, n);
        for (std::size_t p = 0; p < std::size_t(w) * h; ++p)
            for (int c = 0; c < 3; ++c) {
                double e = double(decoded[i][4 * p + c]) - double(src[4 * p + c]);
                se += e * e, ae += std::fabs(e), ++count;
            }
    }
    return {10.0 * std::log10(255.0 * 255.0 / std::max(1e-12, se / count)), ae / count};
}

std::vector<std::uint8_t> bytesOf(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

// Top-level MP4 boxes in file order.
std::vector<std::string> mp4Boxes(const std::vector<std::uint8_t>& b) {
    std::vector<std::string> boxes;
    std::size_t at = 0;
    while (at + 8 <= b.size()) {
        std::uint64_t size = std::uint64_t(b[at]) << 24 | b[at + 1] << 16 | b[at + 2] << 8 | b[at + 3];
        boxes.emplace_back(reinterpret_cast<const char*>(&b[at + 4]), 4);
        if (size < 8) break;
        at += size;
    }
    return boxes;
}

struct Case {
    VideoFormat format;
    const char* codec;
    const char* pixelFormat;
    double minPsnr, maxMeanAbs;
};

class VideoEncode : public ::testing::TestWithParam<Case> {};

TEST_P(VideoEncode, DecodesToEveryFrameWithinTheCodecsError) {
    const Case c = GetParam();
    const std::uint32_t w = 96, h = 64, n = 24;
    const fs::path path = test::scratchDir() / fileName(c.format);
    VideoSettings s{c.format, w, h, n, 24.0};
    int calls = 0;
    encodeVideo(path, s, [&](std::uint32_t i) { ++calls; return testFrame(w, h, i, n); });
    EXPECT_EQ(calls, c.format == VideoFormat::Gif ? 2 * int(n) : int(n));
    DecodedVideo v = decodeVideo(path);
    EXPECT_EQ(v.codec, c.codec);
    EXPECT_EQ(v.pixelFormat, c.pixelFormat);
    EXPECT_EQ(v.width, w);
    EXPECT_EQ(v.height, h);
    // Exactly n frames: the loop does not repeat frame 0 at its end.
    ASSERT_EQ(v.frames.size(), n);
    Error e = compare(v.frames, w, h, n);
    EXPECT_GE(e.psnr, c.minPsnr);
    EXPECT_LE(e.meanAbs, c.maxMeanAbs);
    RecordProperty("psnr_db", std::to_string(e.psnr));
    RecordProperty("mean_abs_codes", std::to_string(e.meanAbs));
    std::printf("%s: PSNR %.2f dB, mean |error| %.3f codes, %zu bytes\n", formatName(c.format).c_str(), e.psnr,
                e.meanAbs, std::size_t(fs::file_size(path)));
    // One second of video at 24 fps, each frame one frame time long (the last one too).
    if (c.format != VideoFormat::Gif) {
        EXPECT_NEAR(v.fps, 24.0, 1e-6);
        EXPECT_NEAR(v.durationSeconds, 1.0, 0.05);
    }
}

INSTANTIATE_TEST_SUITE_P(Formats, VideoEncode,
                         ::testing::Values(Case{VideoFormat::Mp4, "h264", "yuv420p", 35.0, 1.5},
                                           Case{VideoFormat::Webm, "vp9", "yuv420p", 34.0, 2.5},
                                           Case{VideoFormat::Gif, "gif", "bgra", 32.0, 3.0}),
                         [](const auto& info) { return formatName(info.param.format); });

TEST(VideoEncode, Mp4HasItsIndexBeforeTheMediaData) {
    const fs::path path = test::scratchDir() / "turntable.mp4";
    encodeVideo(path, {VideoFormat::Mp4, 64, 64, 6, 24.0}, [](std::uint32_t i) { return testFrame(64, 64, i, 6); });
    auto boxes = mp4Boxes(bytesOf(path));
    auto moov = std::find(boxes.begin(), boxes.end(), "moov"), mdat = std::find(boxes.begin(), boxes.end(), "mdat");
    ASSERT_NE(moov, boxes.end());
    ASSERT_NE(mdat, boxes.end());
    EXPECT_LT(moov, mdat) << "+faststart moves the moov box before mdat";
}

TEST(VideoEncode, GifLoopsForever) {
    const fs::path path = test::scratchDir() / "turntable.gif";
    encodeVideo(path, {VideoFormat::Gif, 32, 32, 4, 10.0}, [](std::uint32_t i) { return testFrame(32, 32, i, 4); });
    auto b = bytesOf(path);
    const std::string netscape = "NETSCAPE2.0";
    auto it = std::search(b.begin(), b.end(), netscape.begin(), netscape.end());
    ASSERT_NE(it, b.end());
    const std::size_t at = std::size_t(it - b.begin()) + netscape.size();
    ASSERT_LT(at + 4, b.size());
    EXPECT_EQ(b[at + 2] | b[at + 3] << 8, 0) << "loop count 0 = forever";
    // 10 fps: every delay 10 cs (graphic control extensions 21 F9 04, delay at bytes 4..5).
    int delays = 0;
    for (std::size_t i = 0; i + 6 < b.size(); ++i)
        if (b[i] == 0x21 && b[i + 1] == 0xF9 && b[i + 2] == 0x04) {
            EXPECT_EQ(b[i + 4] | b[i + 5] << 8, 10);
            ++delays;
        }
    EXPECT_EQ(delays, 4);
}

TEST(VideoEncode, OddSidesArePaddedForFourTwoZero) {
    const fs::path path = test::scratchDir() / "turntable.mp4";
    encodeVideo(path, {VideoFormat::Mp4, 63, 45, 3, 24.0}, [](std::uint32_t i) { return testFrame(63, 45, i, 3); });
    DecodedVideo v = decodeVideo(path);
    EXPECT_EQ(v.width, 64u);
    EXPECT_EQ(v.height, 46u);
    EXPECT_EQ(v.frames.size(), 3u);
}

TEST(VideoEncode, TheSameFramesGiveTheSameBytes) {
    const fs::path dir = test::scratchDir();
    for (VideoFormat f : {VideoFormat::Mp4, VideoFormat::Webm, VideoFormat::Gif}) {
        auto source = [](std::uint32_t i) { return testFrame(48, 32, i, 5); };
        encodeVideo(dir / "a", {f, 48, 32, 5, 24.0}, source);
        encodeVideo(dir / "b", {f, 48, 32, 5, 24.0}, source);
        EXPECT_EQ(bytesOf(dir / "a"), bytesOf(dir / "b")) << formatName(f);
    }
}

TEST(VideoEncode, AWrongFrameSizeIsAnError) {
    const fs::path path = test::scratchDir() / "turntable.mp4";
    EXPECT_THROW(encodeVideo(path, {VideoFormat::Mp4, 64, 64, 2, 24.0},
                             [](std::uint32_t) { return std::vector<std::uint8_t>(10); }),
                 std::runtime_error);
}

TEST(VideoEncode, LibraryVersionsNameFfmpeg) { EXPECT_NE(videoLibraryVersions().find("libavcodec"), std::string::npos); }

}  // namespace
}  // namespace heliograph::video
