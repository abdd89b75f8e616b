// `heliograph render` end to end through the real binary, as issue 4's user runs it: frames and a
// contact sheet of the requested size (read back with OpenImageIO), linear EXR frames, --json with
// one GPU time per frame, the turntable angle, --sky with --spin environment through a named
// camera, tone mapping, exposure, MSAA, transparent and coloured backgrounds, and the bad-input
// contract (exit 2, one stderr line naming the culprit, no output directory, earlier output kept).
// Small images and few frames keep each run around a second on lavapipe.
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "formats/image/image_writers.h"
#include "tests/robustness/cli_runner.h"
#include "tests/support/test_paths.h"

namespace fs = std::filesystem;

namespace heliograph::test {
namespace {

using robustness::describe;
using robustness::RunResult;

const fs::path kShowroom = fs::path(HELIOGRAPH_SOURCE_DIR) / "examples" / "showroom";

// One BRDF LUT cache for every test process of this binary (content-addressed, locked per key):
// the LUT is baked once per build, not once per test case, and the user's cache is never touched.
const std::string kCache = HELIOGRAPH_RENDER_CLI_CACHE;

RunResult render(std::vector<std::string> args) {
    args.insert(args.begin(), "render");
    args.push_back("--cache");
    args.push_back(kCache);
    return robustness::runHeliograph(args, std::chrono::seconds(180));
}

struct Image {
    int width = 0, height = 0, channels = 0;
    std::vector<float> pixels;  // 8-bit files: 0..255
    float at(int x, int y, int c) const { return pixels[(std::size_t(y) * width + x) * channels + c]; }
    float alpha(int x, int y) const { return at(x, y, channels - 1); }
    double mean(int c) const {
        double sum = 0;
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) sum += at(x, y, c);
        return sum / (double(width) * height);
    }
    bool operator==(const Image& o) const {
        return width == o.width && height == o.height && channels == o.channels && pixels == o.pixels;
    }
};

// Reads any file OpenImageIO opens; 8-bit files keep their byte values, floats stay linear.
Image readImage(const fs::path& path) {
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) {
        ADD_FAILURE() << "cannot open " << path << ": " << OIIO::geterror();
        return {};
    }
    const OIIO::ImageSpec& spec = in->spec();
    Image img{spec.width, spec.height, spec.nchannels, {}};
    img.pixels.resize(std::size_t(img.width) * img.height * img.channels);
    if (spec.format == OIIO::TypeDesc::UINT8) {
        std::vector<std::uint8_t> bytes(img.pixels.size());
        EXPECT_TRUE(in->read_image(0, 0, 0, img.channels, OIIO::TypeDesc::UINT8, bytes.data())) << in->geterror();
        for (std::size_t i = 0; i < bytes.size(); ++i) img.pixels[i] = bytes[i];
    } else {
        EXPECT_TRUE(in->read_image(0, 0, 0, img.channels, OIIO::TypeDesc::FLOAT, img.pixels.data())) << in->geterror();
    }
    return img;
}

std::string formatOf(const fs::path& path) {
    auto in = OIIO::ImageInput::open(path.string());
    return in ? std::string(in->format_name()) : "";
}

std::string frameName(int i, const char* ext = "png") { return fmt::format("frame.{:04d}.{}", i, ext); }

// What is in `dir` (recursively: by relative path), sorted; to see nothing was added or left behind.
std::vector<std::string> listing(const fs::path& dir, bool recursive = true) {
    std::vector<std::string> names;
    if (!fs::exists(dir)) return names;
    if (recursive) {
        for (const auto& e : fs::recursive_directory_iterator(dir))
            names.push_back(fs::relative(e.path(), dir).string());
    } else {
        for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

bool has(const std::vector<std::string>& args, const std::string& option) {
    return std::find(args.begin(), args.end(), option) != args.end();
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

nlohmann::json parseJson(const RunResult& r) {
    try {
        return nlohmann::json::parse(r.out);
    } catch (const std::exception& e) {
        ADD_FAILURE() << "stdout is not JSON (" << e.what() << "):\n" << describe(r);
        return nlohmann::json::object();
    }
}

// The issue's third command needs a scene with a camera at /World/Cam: the showroom's creased
// cube (copied with what it references) under a layer that adds one.
fs::path writeShotWithCamera(const fs::path& dir) {
    fs::copy(kShowroom / "creased_cube.usda", dir / "creased_cube.usda");
    fs::copy(kShowroom / "studio.hdr", dir / "studio.hdr");
    fs::create_directories(dir / "cages");
    fs::copy(kShowroom / "cages" / "creased_cube_cage.usda", dir / "cages" / "creased_cube_cage.usda");
    std::ofstream(dir / "shot.usda") << R"(#usda 1.0
(
    defaultPrim = "World"
    subLayers = [@./creased_cube.usda@]
    upAxis = "Y"
)

over "World"
{
    def Camera "Cam"
    {
        float focalLength = 35
        double3 xformOp:translate = (0, 0.25, 3.5)
        uniform token[] xformOpOrder = ["xformOp:translate"]
    }
}
)";
    return dir / "shot.usda";
}

TEST(RenderCli, FramesAndContactSheetHaveTheRequestedSizeAndLayout) {
    const fs::path dir = scratchDir();
    const fs::path out = dir / "out" / "frames";  // the parent does not exist yet
    // A cache of its own (constant ambient: nothing to bake), so the frames are rendered here and
    // their progress shown, however often the test runs.
    const std::vector<std::string> args = {"render", (kShowroom / "creased_cube.usda").string(), "--frames", "5",
                                           "--size", "96x64", "--msaa", "1", "--complexity", "low", "-o", out.string(),
                                           "--cache", (dir / "cache").string()};
    RunResult r = robustness::runHeliograph(args, std::chrono::seconds(180));
    ASSERT_EQ(r.status, 0) << describe(r);
    EXPECT_NE(r.out.find("rendered 5 frames"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("from the cache"), std::string::npos) << r.out;
    // stdout is a pipe here: no progress (live progress is for a terminal, JSON lines for --json).
    EXPECT_EQ(r.err.find("5/5"), std::string::npos) << "progress although stdout is not a terminal:\n" << r.err;
    RunResult again = robustness::runHeliograph(args, std::chrono::seconds(180));
    ASSERT_EQ(again.status, 0) << describe(again);
    EXPECT_NE(again.out.find("(from the cache)"), std::string::npos) << "the same render twice:\n" << again.out;
    std::vector<std::string> expected = {"contact_sheet.png"};
    for (int i = 1; i <= 5; ++i) expected.push_back(frameName(i));
    expected.push_back("render.json");  // the manifest that makes the directory an output of ours
    EXPECT_EQ(listing(out), expected);
    EXPECT_EQ(listing(dir / "out", false), (std::vector<std::string>{"frames"}));  // no staging left beside it
    std::vector<Image> frames;
    for (int i = 1; i <= 5; ++i) {
        frames.push_back(readImage(out / frameName(i)));
        EXPECT_EQ(formatOf(out / frameName(i)), "png");
        EXPECT_EQ(frames.back().width, 96);
        EXPECT_EQ(frames.back().height, 64);
        EXPECT_EQ(frames.back().channels, 4);
    }
    EXPECT_FALSE(frames[0] == frames[1]) << "the turntable did not turn";
    // ceil(sqrt(5)) = 3 columns of 96-wide thumbnails (frames narrower than 256 keep their size),
    // 2 rows of 64; thumbnails at full size are the frames themselves, left to right, top down.
    Image sheet = readImage(out / "contact_sheet.png");
    ASSERT_EQ(sheet.width, 3 * 96);
    ASSERT_EQ(sheet.height, 2 * 64);
    ASSERT_EQ(sheet.channels, 4);
    for (int i = 0; i < 5; ++i) {
        const int x0 = (i % 3) * 96, y0 = (i / 3) * 64;
        int differing = 0;
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 96; ++x)
                for (int c = 0; c < 4; ++c) differing += sheet.at(x0 + x, y0 + y, c) != frames[i].at(x, y, c);
        EXPECT_EQ(differing, 0) << "contact sheet cell " << i << " is not frame " << i + 1;
    }
    // Frames wider than 256 are scaled down to 256-wide thumbnails, keeping their aspect.
    RunResult wide = render({(kShowroom / "creased_cube.usda").string(), "--frames", "1", "--size", "320x160", "--msaa",
                             "1", "-o", (dir / "wide").string()});
    ASSERT_EQ(wide.status, 0) << describe(wide);
    Image wideFrame = readImage(dir / "wide" / frameName(1));
    EXPECT_EQ(wideFrame.width, 320);
    EXPECT_EQ(wideFrame.height, 160);
    Image wideSheet = readImage(dir / "wide" / "contact_sheet.png");
    EXPECT_EQ(wideSheet.width, 256);
    EXPECT_EQ(wideSheet.height, 128);
}

// Frame i of n turns 360 i / n, so the angle depends on i / n alone: frame 2 of 4 is frame 1 of 2
// (180 degrees), frame 0 is the same whatever n, and frame n (which would be frame_000{n+1}) is
// frame 0 again. Rendering is deterministic, so equal angles give equal bytes.
TEST(RenderCli, TheTurntableAngleDependsOnlyOnIOverN) {
    const fs::path dir = scratchDir();
    const std::string scene = (kShowroom / "creased_cube.usda").string();
    RunResult two = render({scene, "--frames", "2", "--size", "48x48", "--msaa", "1", "-o", (dir / "two").string()});
    ASSERT_EQ(two.status, 0) << describe(two);
    RunResult four = render({scene, "--frames", "4", "--size", "48x48", "--msaa", "1", "-o", (dir / "four").string()});
    ASSERT_EQ(four.status, 0) << describe(four);
    EXPECT_EQ(slurp(dir / "two" / frameName(1)), slurp(dir / "four" / frameName(1)));
    EXPECT_EQ(slurp(dir / "two" / frameName(2)), slurp(dir / "four" / frameName(3)));
    EXPECT_NE(slurp(dir / "four" / frameName(1)), slurp(dir / "four" / frameName(3)));
    EXPECT_NE(slurp(dir / "four" / frameName(2)), slurp(dir / "four" / frameName(4)));
}

TEST(RenderCli, JsonReportsOneGpuTimePerFrameAndNothingElseOnStdout) {
    const fs::path dir = scratchDir();
    RunResult r = render({(kShowroom / "creased_cube.usda").string(), "--frames", "3", "--size", "40x30", "--msaa", "1",
                          "--json", "-o", (dir / "out").string()});
    ASSERT_EQ(r.status, 0) << describe(r);
    nlohmann::json j = parseJson(r);
    // Progress is JSON lines on stderr, one per frame rendered now (none when the frames were
    // in the cache), the last one complete.
    std::vector<nlohmann::json> events;
    for (const auto& l : r.errLines()) {
        if (!l.starts_with("{")) continue;  // a warning (lavapipe's, say) is not progress
        nlohmann::json e = nlohmann::json::parse(l, nullptr, false);
        ASSERT_FALSE(e.is_discarded()) << "not a JSON line on stderr: " << l;
        if (e.value("event", "") == "frame") events.push_back(e);
    }
    ASSERT_EQ(events.size(), j.value("from_cache", false) ? 0u : 3u) << r.err;
    if (!events.empty()) {
        EXPECT_EQ(events.back()["frames_done"], 3);
        EXPECT_EQ(events.back()["frames_total"], 3);
    }
    ASSERT_TRUE(j.contains("frames")) << r.out;
    ASSERT_EQ(j["frames"].size(), 3u);
    double sum = 0;
    for (int i = 0; i < 3; ++i) {
        const auto& f = j["frames"][i];
        EXPECT_EQ(f["frame"], i + 1);
        EXPECT_EQ(f["file"], frameName(i + 1));
        ASSERT_TRUE(f["gpu_ms"].is_number()) << f;
        const double gpu = f["gpu_ms"].get<double>();
        EXPECT_TRUE(std::isfinite(gpu) && gpu >= 0) << f;
        EXPECT_TRUE(f["wall_ms"].is_number()) << f;
        sum += gpu;
        EXPECT_TRUE(fs::exists(dir / "out" / f["file"].get<std::string>()));
    }
    EXPECT_NEAR(j["timings"]["gpu_total_ms"].get<double>(), sum, 1e-6 * (1 + sum));
    EXPECT_EQ(j["width"], 40);
    EXPECT_EQ(j["height"], 30);
    EXPECT_EQ(j["msaa"], 1);
    EXPECT_EQ(j["output"], (dir / "out").string());
    EXPECT_FALSE(j["device"].get<std::string>().empty());
    ASSERT_TRUE(j.contains("camera")) << r.out;
    EXPECT_TRUE(j["camera"].is_null()) << "the creased cube has no camera: it is framed";
    // The scene's own DomeLight lights it when neither --env nor --sky is given.
    EXPECT_NE(j["environment"].get<std::string>().find("DomeLight /World/Studio"), std::string::npos)
        << j["environment"];
}

// heliograph render model --env studio.hdr --background env --exr (issue 4, second command).
TEST(RenderCli, EnvironmentBackgroundAndLinearExrFrames) {
    const fs::path dir = scratchDir();
    const fs::path out = dir / "out";
    RunResult r = render({(kShowroom / "beacon.gltf").string(), "--env", (kShowroom / "studio.hdr").string(),
                          "--background", "env", "--exr", "--frames", "2", "--size", "64x48", "-o", out.string()});
    ASSERT_EQ(r.status, 0) << describe(r);
    EXPECT_EQ(listing(out), (std::vector<std::string>{"contact_sheet.png", frameName(1, "exr"), frameName(1),
                                                      frameName(2, "exr"), frameName(2), "render.json"}));
    for (int i = 1; i <= 2; ++i) {
        Image png = readImage(out / frameName(i));
        Image exr = readImage(out / frameName(i, "exr"));
        EXPECT_EQ(formatOf(out / frameName(i, "exr")), "openexr");
        ASSERT_EQ(exr.width, 64);
        ASSERT_EQ(exr.height, 48);
        ASSERT_EQ(exr.channels, 4);
        int nonFinite = 0;
        for (float v : exr.pixels) nonFinite += !std::isfinite(v);
        EXPECT_EQ(nonFinite, 0);
        // The environment is drawn behind the object: opaque, lit corners in both files.
        for (auto [x, y] : {std::pair{0, 0}, {63, 0}, {0, 47}, {63, 47}}) {
            EXPECT_EQ(png.alpha(x, y), 255) << x << "," << y;
            EXPECT_FLOAT_EQ(exr.alpha(x, y), 1.0f) << x << "," << y;
            EXPECT_GT(exr.at(x, y, 0) + exr.at(x, y, 1) + exr.at(x, y, 2), 0.0f) << x << "," << y;
        }
        // The PNG is the EXR tone mapped: a brighter linear pixel is never a darker 8-bit one.
        int darkest = 0, brightest = 0;
        auto lum = [&](const Image& im, int p) {
            return im.pixels[p * 4] + im.pixels[p * 4 + 1] + im.pixels[p * 4 + 2];
        };
        for (int p = 0; p < 64 * 48; ++p) {
            if (lum(exr, p) < lum(exr, darkest)) darkest = p;
            if (lum(exr, p) > lum(exr, brightest)) brightest = p;
        }
        EXPECT_GT(lum(exr, brightest), lum(exr, darkest));
        EXPECT_GT(lum(png, brightest), lum(png, darkest));
    }
}

// heliograph render shot.usda --sky "sun=35,120" --spin environment --camera /World/Cam (issue 4).
TEST(RenderCli, SkyTurnsTheEnvironmentSeenThroughTheNamedCamera) {
    const fs::path dir = scratchDir();
    const fs::path shot = writeShotWithCamera(dir);
    RunResult sky = render({shot.string(), "--sky", "sun=35,120", "--spin", "environment", "--camera", "/World/Cam",
                            "--frames", "4", "--size", "48x48", "--msaa", "1", "--json", "-o", (dir / "sky").string()});
    ASSERT_EQ(sky.status, 0) << describe(sky);
    nlohmann::json j = parseJson(sky);
    EXPECT_EQ(j["camera"], "/World/Cam");
    EXPECT_EQ(j["environment"], "SkyLight");  // --sky wins over the scene's DomeLight
    Image f1 = readImage(dir / "sky" / frameName(1)), f3 = readImage(dir / "sky" / frameName(3));
    EXPECT_FALSE(f1 == f3) << "the sky did not turn";

    // The only camera is used unnamed too; without it (the cube alone) the view is framed.
    RunResult unnamed = render(
        {shot.string(), "--frames", "1", "--size", "48x48", "--msaa", "1", "--json", "-o", (dir / "unnamed").string()});
    ASSERT_EQ(unnamed.status, 0) << describe(unnamed);
    EXPECT_EQ(parseJson(unnamed)["camera"], "/World/Cam");
    RunResult named = render({shot.string(), "--camera", "/World/Cam", "--frames", "1", "--size", "48x48", "--msaa",
                              "1", "-o", (dir / "named").string()});
    ASSERT_EQ(named.status, 0) << describe(named);
    RunResult framed = render({(dir / "creased_cube.usda").string(), "--frames", "1", "--size", "48x48", "--msaa", "1",
                               "-o", (dir / "framed").string()});
    ASSERT_EQ(framed.status, 0) << describe(framed);
    EXPECT_EQ(slurp(dir / "unnamed" / frameName(1)), slurp(dir / "named" / frameName(1)));
    EXPECT_NE(slurp(dir / "named" / frameName(1)), slurp(dir / "framed" / frameName(1)));
}

// The sum of an image's mean R, G and B codes.
double luminance(const Image& im) { return im.mean(0) + im.mean(1) + im.mean(2); }

// Tone mapping and exposure are monotonic: +2 EV is brighter, -2 EV darker; each tone mapper is
// its own curve.
TEST(RenderCli, TonemapAndExposureChangeTheImage) {
    const fs::path dir = scratchDir();
    auto run = [&](const std::string& name, std::vector<std::string> extra) {
        std::vector<std::string> args = {(kShowroom / "creased_cube.usda").string(),
                                         "--frames",
                                         "1",
                                         "--size",
                                         "40x40",
                                         "--msaa",
                                         "1",
                                         "-o",
                                         (dir / name).string()};
        args.insert(args.end(), extra.begin(), extra.end());
        RunResult r = render(args);
        EXPECT_EQ(r.status, 0) << describe(r);
        return readImage(dir / name / frameName(1));
    };
    Image neutral = run("neutral", {});
    Image none = run("none", {"--tonemap", "none"});
    Image aces = run("aces", {"--tonemap", "aces"});
    Image brighter = run("plus2", {"--exposure", "2"});
    Image darker = run("minus2", {"--exposure", "-2"});
    ASSERT_EQ(neutral.width, 40);
    EXPECT_FALSE(neutral == none);
    EXPECT_FALSE(neutral == aces);
    EXPECT_FALSE(none == aces);
    EXPECT_GT(luminance(brighter), luminance(neutral) + 3);
    EXPECT_LT(luminance(darker), luminance(neutral) - 3);
}

// --shading seed renders the seed's split sum term for term; the default adds back the energy
// of multiple scattering, so the showroom grid's rough metal spheres are brighter. A misspelt
// choice is refused.
TEST(RenderCli, SeedShadingIsDarkerThanTheEnergyCompensatedDefault) {
    const fs::path dir = scratchDir();
    auto run = [&](const std::string& name, std::vector<std::string> extra) {
        std::vector<std::string> args = {(kShowroom / "spheres.usda").string(),
                                         "--env",
                                         (kShowroom / "studio.hdr").string(),
                                         "--background",
                                         "color",
                                         "--no-key-light",
                                         "--frames",
                                         "1",
                                         "--size",
                                         "48x48",
                                         "--msaa",
                                         "1",
                                         "-o",
                                         (dir / name).string()};
        args.insert(args.end(), extra.begin(), extra.end());
        return render(args);
    };
    RunResult compensated = run("multiscatter", {}), seed = run("seed", {"--shading", "seed"});
    ASSERT_EQ(compensated.status, 0) << describe(compensated);
    ASSERT_EQ(seed.status, 0) << describe(seed);
    EXPECT_GT(luminance(readImage(dir / "multiscatter" / frameName(1))),
              luminance(readImage(dir / "seed" / frameName(1))) + 1.0);
    RunResult bad = run("bad", {"--shading", "physically"});
    EXPECT_EQ(bad.status, 2) << describe(bad);
    EXPECT_FALSE(fs::exists(dir / "bad"));
}

// Transparent: alpha 0 where nothing was drawn, 255 on the object, kept in the PNG and the EXR;
// 4x MSAA leaves partial coverage on the silhouette, 1x none. A flat colour is opaque.
TEST(RenderCli, TransparentBackgroundKeepsAlphaAndMsaaSmoothsItsEdge) {
    const fs::path dir = scratchDir();
    const std::string scene = (kShowroom / "creased_cube.usda").string();
    RunResult r = render({scene, "--background", "transparent", "--msaa", "4", "--exr", "--frames", "1", "--size",
                          "48x48", "-o", (dir / "msaa4").string()});
    ASSERT_EQ(r.status, 0) << describe(r);
    Image png = readImage(dir / "msaa4" / frameName(1));
    Image exr = readImage(dir / "msaa4" / frameName(1, "exr"));
    ASSERT_EQ(png.channels, 4);
    ASSERT_EQ(exr.channels, 4);
    for (auto [x, y] : {std::pair{0, 0}, {47, 0}, {0, 47}, {47, 47}}) {
        EXPECT_EQ(png.alpha(x, y), 0) << x << "," << y;
        EXPECT_EQ(exr.alpha(x, y), 0.0f) << x << "," << y;
    }
    EXPECT_EQ(png.alpha(24, 24), 255);  // the cube, framed in the middle
    EXPECT_FLOAT_EQ(exr.alpha(24, 24), 1.0f);
    auto partial = [](const Image& im) {
        int n = 0;
        for (int y = 0; y < im.height; ++y)
            for (int x = 0; x < im.width; ++x) n += im.alpha(x, y) > 0 && im.alpha(x, y) < 255;
        return n;
    };
    EXPECT_GT(partial(png), 0) << "4x MSAA left no partially covered pixel";

    RunResult one = render({scene, "--background", "transparent", "--msaa", "1", "--frames", "1", "--size", "48x48",
                            "-o", (dir / "msaa1").string()});
    ASSERT_EQ(one.status, 0) << describe(one);
    EXPECT_EQ(partial(readImage(dir / "msaa1" / frameName(1))), 0);

    // --msaa 8: used where the device has it, else clamped with a warning (lavapipe has 1 and 4).
    RunResult eight = render({scene, "--background", "color", "--background-color", "1,0,0", "--msaa", "8", "--json",
                              "--frames", "1", "--size", "48x48", "-o", (dir / "msaa8").string()});
    ASSERT_EQ(eight.status, 0) << describe(eight);
    const int used = parseJson(eight)["msaa"].get<int>();
    EXPECT_TRUE(used == 8 || used == 4 || used == 1) << used;
    if (used != 8) EXPECT_NE(eight.err.find("--msaa 8 is not supported"), std::string::npos) << eight.err;
    Image red = readImage(dir / "msaa8" / frameName(1));
    EXPECT_EQ(red.alpha(0, 0), 255);
    EXPECT_GT(red.at(0, 0, 0), red.at(0, 0, 1) + 100);
    EXPECT_GT(red.at(0, 0, 0), red.at(0, 0, 2) + 100);
}

// Each refusal: exit 2, exactly one stderr line "heliograph: error: ..." naming the culprit,
// nothing on stdout, no output directory (nor its parent) created, an earlier output untouched.
TEST(RenderCli, BadInputIsOneLineExitTwoAndWritesNothing) {
    const fs::path dir = scratchDir();
    const std::string scene = (kShowroom / "creased_cube.usda").string();
    const fs::path earlier = dir / "earlier";
    ASSERT_EQ(render({scene, "--frames", "2", "--size", "32x32", "--msaa", "1", "-o", earlier.string()}).status, 0);
    std::map<std::string, std::string> before;
    for (const auto& name : listing(earlier)) before[name] = slurp(earlier / name);

    {
        std::ofstream(dir / "garbage.hdr") << "#?RADIANCE\nthis is not an image";
        std::ofstream(dir / "typo.usda") << "#usda 1.0\ndef Xform \"World\" {\n    flaot x = 1\n}\n";
        std::ofstream(dir / "future.usda") << "#usda 9.9\ndef Xform \"World\" {\n}\n";
        image::FloatImage square{32, 32, 3, std::vector<float>(32 * 32 * 3, 1.0f)};
        image::writeExr(dir / "square.exr", square);
    }
    const std::vector<std::string> inputs = listing(dir);
    struct Case {
        std::vector<std::string> args;
        std::string culprit;  // what the line must name
    };
    const std::string missing = (dir / "missing.usda").string();
    const std::vector<Case> cases = {
        {{scene, "--camera", "/World/NoSuchCam"}, scene + ": --camera /World/NoSuchCam names no camera"},
        {{scene, "--size", "0x64"}, "--size"},
        {{scene, "--size", "4294967360x64"}, "--size"},  // once wrapped around to 64x64
        {{missing}, missing},
        {{scene, "--env", (dir / "garbage.hdr").string()}, (dir / "garbage.hdr").string()},
        {{scene, "--env", (dir / "square.exr").string()}, (dir / "square.exr").string()},
        {{scene, "--env", (kShowroom / "studio.hdr").string(), "--sky", "sun=35,120"}, "--env"},
        {{scene, "--sky", "sun=35,120 cloudy=1"}, "cloudy"},
        {{scene, "--frames", "0"}, "--frames"},
        {{scene, "--msaa", "2"}, "--msaa"},
        {{scene, "--exposure", "nan"}, "--exposure"},
        {{scene, "--background-color", "-1,0,0"}, "--background-color"},
        {{(dir / "typo.usda").string()}, (dir / "typo.usda").string() + ":3:5: unknown value type 'flaot'"},
        {{(dir / "future.usda").string()}, (dir / "future.usda").string() + ":1:7: unsupported usda version"},
    };
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Case& c = cases[i];
        SCOPED_TRACE(c.args.size() > 1 ? c.args[1] + " " + c.args[2] : c.args[0]);
        // Every other case aims at the earlier output, the others at a directory (and parent)
        // that does not exist. Small settings, should a refusal be missed and the render run.
        const fs::path target = i % 2 ? earlier : dir / "new" / "frames";
        std::vector<std::string> args = c.args;
        if (!has(args, "--frames")) args.insert(args.end(), {"--frames", "2"});
        if (!has(args, "--size")) args.insert(args.end(), {"--size", "32x32"});
        args.insert(args.end(), {"-o", target.string()});
        RunResult r = render(args);
        EXPECT_EQ(r.status, 2) << describe(r);
        EXPECT_EQ(r.out, "") << describe(r);
        EXPECT_EQ(r.errLines().size(), 1u) << describe(r);
        EXPECT_EQ(r.err.rfind("heliograph: error: ", 0), 0u) << r.err;
        EXPECT_NE(r.err.find(c.culprit), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(dir / "new")) << "a refused render created its output's parent";
        EXPECT_EQ(listing(dir), inputs) << "a refused render left something behind";
    }
    for (const auto& [name, bytes] : before) EXPECT_EQ(slurp(earlier / name), bytes) << name;
}

// The shared OpenUSD DomeLight scene: two cameras (neither used unless named), a lat-long PNG
// dome; and a shared binary glTF with EXR frames (issue 4's second command).
TEST(RenderCli, SharedAssetsCamerasDomeLightAndAGlb) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    const fs::path dome = assets / "usd" / "openusd" / "testUsdImagingGLDomeLight" / "domeLightYup.usda";
    const fs::path glb =
        assets / "gltf" / "MetalRoughSpheresNoTextures" / "glTF-Binary" / "MetalRoughSpheresNoTextures.glb";
    if (!fs::exists(dome) || !fs::exists(glb)) GTEST_SKIP() << "shared assets incomplete";
    const fs::path dir = scratchDir();
    // The small showroom HDR where the dome's 1024x512 texture is not what is tested.
    const std::string studio = (kShowroom / "studio.hdr").string();
    auto run = [&](const fs::path& scene, const std::string& name, std::vector<std::string> extra) {
        std::vector<std::string> args = {scene.string(),       "--size", "40x40", "--msaa", "1", "--json", "-o",
                                         (dir / name).string()};
        if (!has(extra, "--frames")) args.insert(args.end(), {"--frames", "1"});
        args.insert(args.end(), extra.begin(), extra.end());
        return render(args);
    };
    RunResult back = run(dome, "back", {"--camera", "/Scene/BackCamera"});
    ASSERT_EQ(back.status, 0) << describe(back);
    nlohmann::json jb = parseJson(back);
    EXPECT_EQ(jb["camera"], "/Scene/BackCamera");
    EXPECT_NE(jb["environment"].get<std::string>().find("testImage.png"), std::string::npos) << jb["environment"];
    RunResult front = run(dome, "front", {"--camera", "/Scene/FrontCamera", "--env", studio});
    ASSERT_EQ(front.status, 0) << describe(front);
    EXPECT_EQ(parseJson(front)["camera"], "/Scene/FrontCamera");
    // Two cameras and none named: framed from the bounds, another view.
    RunResult framed = run(dome, "framed", {"--env", studio});
    ASSERT_EQ(framed.status, 0) << describe(framed);
    nlohmann::json jf = parseJson(framed);
    ASSERT_TRUE(jf.contains("camera")) << framed.out;
    EXPECT_TRUE(jf["camera"].is_null());
    EXPECT_FALSE(readImage(dir / "front" / frameName(1)) == readImage(dir / "framed" / frameName(1)));
    RunResult bad = run(dome, "bad", {"--camera", "/Scene/SideCamera"});
    EXPECT_EQ(bad.status, 2) << describe(bad);
    ASSERT_EQ(bad.errLines().size(), 1u) << describe(bad);
    EXPECT_NE(bad.err.find("(cameras: /Scene/FrontCamera, /Scene/BackCamera)"), std::string::npos) << bad.err;
    EXPECT_FALSE(fs::exists(dir / "bad"));

    RunResult spheres = run(glb, "glb", {"--env", studio, "--background", "env", "--exr", "--frames", "2"});
    ASSERT_EQ(spheres.status, 0) << describe(spheres);
    EXPECT_EQ(parseJson(spheres)["frames"].size(), 2u);
    for (int i = 1; i <= 2; ++i) {
        Image exr = readImage(dir / "glb" / frameName(i, "exr"));
        EXPECT_EQ(exr.width, 40);
        EXPECT_EQ(exr.channels, 4);
        EXPECT_FLOAT_EQ(exr.alpha(0, 0), 1.0f);
    }
    Image sheet = readImage(dir / "glb" / "contact_sheet.png");
    EXPECT_EQ(sheet.width, 2 * 40);
    EXPECT_EQ(sheet.height, 40);
}

}  // namespace
}  // namespace heliograph::test
