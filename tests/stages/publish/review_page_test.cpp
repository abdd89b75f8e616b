// What `heliograph run --video mp4 --thumbnails --json` delivers for the showroom (small frames),
// once for the suite:
//  - the review page as a supervisor opens it: OUT/index.html from file:// in Debian's headless
//    chromium, driven through the DevTools protocol (tests/support/headless_browser.h). Every
//    image and every video on the page loads (no broken resource), the page requests nothing but
//    its own files (no network), the frame scrubber steps with the arrow keys (wrapping, as the
//    turntable loops) and with Home / End, and each step shows the frame it says. The screenshot
//    is kept beside the test binary (review_page.png) to be looked at. Skips, saying why, when
//    chromium is absent.
//  - the published video decodes (libavformat) to as many frames as the run rendered, each within
//    H.264's expected error of its PNG (PSNR >= 30 dB: 64x64 frames are mostly edges for 4:2:0),
//    the thumbnails, cards and the layer pointing at them are there for USD scenes only, and a
//    second run runs nothing;
//  - progress: with --json, stderr is JSON lines whose counts end complete; without it and with
//    stdout not a terminal, no progress is printed.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <optional>

#include "formats/image/image_reader.h"
#include "formats/video/video_loader.h"
#include "tests/robustness/cli_runner.h"
#include "tests/support/headless_browser.h"
#include "tests/support/test_paths.h"

namespace heliograph::test {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kShowroom = fs::path(HELIOGRAPH_SOURCE_DIR) / "examples" / "showroom";

// Resolves when every <img> has loaded or failed: [{src, ok}].
constexpr const char* kImages = R"(Promise.all(Array.from(document.images).map(i =>
  i.complete ? i : new Promise(r => { i.addEventListener('load', () => r(i)); i.addEventListener('error', () => r(i)); })
)).then(list => list.map(i => ({src: i.currentSrc || i.src, ok: i.complete && i.naturalWidth > 0}))))";

// Resolves when every <video> has its first frame or failed: [{src, ok, width, duration}].
constexpr const char* kVideos = R"(Promise.all(Array.from(document.querySelectorAll('video')).map(v => {
  const done = () => ({src: v.currentSrc || v.src, ok: v.readyState >= 2 && !v.error, width: v.videoWidth,
                      duration: v.duration, error: v.error ? v.error.code : 0});
  if (v.readyState >= 2 || v.error) return done();
  return new Promise(r => { v.addEventListener('loadeddata', () => r(done())); v.addEventListener('error', () => r(done())); });
})))";

// The first scrubber's state once its image has loaded: {index, src, counter, ok}.
constexpr const char* kScrubber = R"((() => {
  const s = document.querySelector('.scrubber'), img = s.querySelector('img');
  const state = () => ({index: Number(s.dataset.index), src: img.src, counter: s.querySelector('.counter').textContent,
                        ok: img.complete && img.naturalWidth > 0, frames: JSON.parse(s.dataset.frames)});
  if (img.complete) return state();
  return new Promise(r => { img.addEventListener('load', () => r(state())); img.addEventListener('error', () => r(state())); });
})())";

constexpr int kFrames = 4;

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::size_t at = 0;
    while (at < text.size()) {
        std::size_t nl = text.find('\n', at);
        if (nl == std::string::npos) nl = text.size();
        if (nl > at) out.push_back(text.substr(at, nl - at));
        at = nl + 1;
    }
    return out;
}

// Each test case runs in its own process (ctest), each with its own output; they share one
// artifact cache (safe across processes: a lock per key), so only the first one renders.
class Delivery : public ::testing::Test {
protected:
    static fs::path dir() { return fs::temp_directory_path() / ("heliograph-delivery-" + std::to_string(::getpid())); }
    static fs::path out() { return dir() / "out"; }
    static robustness::RunResult run(bool json) {
        std::vector<std::string> args = {"run", kShowroom.string(), "--out", out().string(), "--cache",
                                         std::string(HELIOGRAPH_DELIVERY_CACHE), "--frames", std::to_string(kFrames), "--size",
                                         "64x64", "--video", "mp4", "--thumbnails"};
        if (json) args.push_back("--json");
        return robustness::runHeliograph(args, std::chrono::seconds(600));
    }
    static void SetUpTestSuite() {
        fs::remove_all(dir());
        first_ = new robustness::RunResult(run(true));
    }
    static void TearDownTestSuite() {
        delete first_;
        fs::remove_all(dir());
    }
    void SetUp() override { ASSERT_EQ(first_->status, 0) << robustness::describe(*first_); }
    static robustness::RunResult* first_;
};
robustness::RunResult* Delivery::first_ = nullptr;

TEST_F(Delivery, EachSceneGetsItsVideoAndEachUsdSceneItsThumbnailCardsAndLayer) {
    for (const char* stem : {"spheres", "seed_spheres", "creased_cube", "beacon"}) {
        const fs::path scene = out() / stem;
        const video::DecodedVideo v = video::decodeVideo(scene / "turntable.mp4");
        EXPECT_EQ(v.codec, "h264") << stem;
        EXPECT_EQ(v.frames.size(), std::size_t(kFrames)) << stem;
        EXPECT_EQ(v.width, 64u);
        // Each decoded frame against the PNG it was encoded from (the run's own frame list).
        std::vector<fs::path> pngs;
        for (const auto& f : fs::directory_iterator(scene / "frames"))
            if (f.path().extension() == ".png") pngs.push_back(f.path());
        std::sort(pngs.begin(), pngs.end());
        ASSERT_EQ(pngs.size(), v.frames.size()) << stem;
        for (std::size_t i = 0; i < pngs.size(); ++i) {
            const image::FloatImage png = image::readImage(pngs[i]);
            ASSERT_EQ(std::size_t(png.width) * png.height * 4, v.frames[i].size()) << pngs[i];
            double squared = 0;
            std::size_t n = 0;
            for (std::size_t p = 0; p < std::size_t(png.width) * png.height; ++p) {
                const float alpha = png.channels == 4 ? png.pixels[p * 4 + 3] : 1.0f;  // over black, as encoded
                for (int c = 0; c < 3; ++c, ++n) {
                    const double ref = 255.0 * png.pixels[p * png.channels + c] * alpha;
                    const double d = double(v.frames[i][p * 4 + c]) - ref;
                    squared += d * d;
                }
            }
            const double psnr = 10.0 * std::log10(255.0 * 255.0 / std::max(squared / double(n), 1e-12));
            EXPECT_GE(psnr, 30.0) << stem << " frame " << i;
            std::printf("%s frame %zu: PSNR %.1f dB against its PNG\n", stem, i, psnr);
        }
        const bool usd = std::string(stem) != "beacon";
        EXPECT_EQ(fs::exists(scene / "thumbnails" / (std::string(stem) + ".png")), usd) << stem;
        for (const char* face : {"XPos", "XNeg", "YPos", "YNeg", "ZPos", "ZNeg"})
            EXPECT_EQ(fs::exists(scene / "cards" / fmt::format("{}_{}.png", stem, face)), usd) << stem << face;
        const fs::path layer = scene / (std::string(stem) + "_thumbnail.usda");
        EXPECT_EQ(fs::exists(layer), usd) << stem;
        if (!usd) continue;
        std::ifstream in(layer);
        const std::string text{std::istreambuf_iterator<char>(in), {}};
        EXPECT_NE(text.find("AssetPreviewsAPI"), std::string::npos) << text;
        EXPECT_NE(text.find(fmt::format("asset defaultImage = @./thumbnails/{}.png@", stem)), std::string::npos);
        EXPECT_NE(text.find(fmt::format("asset model:cardTextureZNeg = @./cards/{}_ZNeg.png@", stem)),
                  std::string::npos);
        EXPECT_NE(text.find("over \"World\""), std::string::npos) << text;
    }
    EXPECT_FALSE(fs::exists(kShowroom / "thumbnails")) << "nothing is written beside the assets";
    EXPECT_FALSE(fs::exists(kShowroom / "cards"));
}

TEST_F(Delivery, ProgressIsJsonLinesWithJsonAndQuietWhenStdoutIsNotATerminal) {
    nlohmann::json last;
    int events = 0;
    for (const auto& l : lines(first_->err)) {
        const nlohmann::json j = nlohmann::json::parse(l, nullptr, false);
        ASSERT_FALSE(j.is_discarded()) << "not a JSON line: " << l;
        ASSERT_TRUE(j.contains("event")) << l;
        last = j, ++events;
    }
    // At least a Publish a scene finished (the suite's other cases may have filled the cache, so
    // that nothing upstream ran), and the last event says the run is complete.
    ASSERT_GE(events, 5);
    EXPECT_EQ(last["event"], "done");
    EXPECT_EQ(last["stages_done"], last["stages_total"]);
    EXPECT_EQ(last["scenes_done"], 4);
    EXPECT_EQ(last["scenes_total"], 4);
    // The same run again: nothing to do, and without --json (stdout is a pipe here) no progress.
    const auto again = run(false);
    ASSERT_EQ(again.status, 0) << robustness::describe(again);
    // (Warnings may still be printed: they are not progress.)
    EXPECT_EQ(again.err.find('\r'), std::string::npos) << "a live line although stdout is not a terminal";
    EXPECT_EQ(again.err.find("ETA"), std::string::npos) << again.err;
    EXPECT_EQ(again.err.find("\"event\""), std::string::npos) << again.err;
    EXPECT_NE(again.out.find("stages: 0 ran"), std::string::npos) << again.out;
}

TEST_F(Delivery, TheReviewPageLoadsEveryImageAndVideoAndItsScrubberSteps) {
    if (auto why = HeadlessBrowser::unavailable()) GTEST_SKIP() << *why;
    const fs::path dir = scratchDir();
    const fs::path out = Delivery::out();
    const int frames = kFrames;
    ASSERT_TRUE(fs::exists(out / "index.html"));

    std::optional<HeadlessBrowser> started;
    try {
        started.emplace(dir / "profile");
    } catch (const std::runtime_error& e) {  // installed but cannot start here: say so, skip
        GTEST_SKIP() << "chromium does not start: " << e.what();
    }
    HeadlessBrowser& browser = *started;
    browser.open("file://" + fs::absolute(out / "index.html").string());

    const json images = browser.evaluate(kImages);
    ASSERT_GT(images.size(), 8u) << images.dump();
    for (const auto& i : images) EXPECT_TRUE(i["ok"].get<bool>()) << "broken image " << i["src"];
    const json videos = browser.evaluate(kVideos);
    EXPECT_EQ(videos.size(), 4u) << "one video per showroom scene: " << videos.dump();
    for (const auto& v : videos) {
        EXPECT_TRUE(v["ok"].get<bool>()) << "video does not play: " << v.dump();
        EXPECT_EQ(v.value("width", 0), 64) << v.dump();
    }

    // The scrubber: focused, stepped by keys as the keyboard sends them.
    json s = browser.evaluate(kScrubber);
    EXPECT_EQ(s["index"], 0);
    browser.evaluate("document.querySelector('.scrubber').focus(), true");
    auto expectFrame = [&](int index, const char* after) {
        json st = browser.evaluate(kScrubber);
        EXPECT_EQ(st["index"], index) << after;
        ASSERT_EQ(st["frames"].size(), std::size_t(frames)) << st.dump();
        const std::string expected = st["frames"][std::size_t(index)].get<std::string>();
        EXPECT_TRUE(st["src"].get<std::string>().ends_with(expected)) << st.dump();
        EXPECT_EQ(st["counter"], fmt::format("{} / {}", index + 1, frames)) << after;
        EXPECT_TRUE(st["ok"].get<bool>()) << "frame " << index << " does not load";
    };
    browser.press("ArrowRight", 39);
    expectFrame(1, "ArrowRight");
    browser.press("ArrowRight", 39);
    expectFrame(2, "ArrowRight twice");
    browser.press("End", 35);
    expectFrame(frames - 1, "End");
    browser.press("ArrowRight", 39);
    expectFrame(0, "ArrowRight past the last frame wraps");
    browser.press("ArrowLeft", 37);
    expectFrame(frames - 1, "ArrowLeft before the first wraps");
    browser.press("Home", 36);
    expectFrame(0, "Home");

    for (const auto& url : browser.requestedUrls())
        EXPECT_TRUE(url.starts_with("file://") || url.starts_with("data:")) << "network request: " << url;

    const auto png = browser.screenshot();
    ASSERT_GT(png.size(), 1000u);
    const fs::path shot = fs::path(HELIOGRAPH_TEST_ARTIFACTS) / "review_page.png";
    fs::create_directories(shot.parent_path());
    std::ofstream(shot, std::ios::binary).write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
    RecordProperty("screenshot", shot.string());
    std::printf("screenshot: %s\n", shot.c_str());
}

}  // namespace
}  // namespace heliograph::test
