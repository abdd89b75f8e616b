// `render` and `run` are one pipeline with one set of defaults (issue 22): the same scene makes
// the same frames through both, named alike (usdrecord's frame.####.png from a start frame), the
// key light only where the scene has no light and no environment is given, the same cube size.
#include "tests/robustness/cli_runner.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace heliograph::test {
namespace {
namespace fs = std::filesystem;
using robustness::describe;
using robustness::RunResult;

const fs::path kShowroom = fs::path(HELIOGRAPH_SOURCE_DIR) / "examples" / "showroom";

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// The showroom's creased cube (lit by its own DomeLight) alone in a directory, as `run` wants it.
fs::path creasedCubeDir(const fs::path& dir) {
    fs::create_directories(dir / "cages");
    fs::copy(kShowroom / "creased_cube.usda", dir / "creased_cube.usda");
    fs::copy(kShowroom / "studio.hdr", dir / "studio.hdr");
    fs::copy(kShowroom / "cages" / "creased_cube_cage.usda", dir / "cages" / "creased_cube_cage.usda");
    return dir;
}

// A lit-by-nothing scene: one sphere, no light, no DomeLight.
fs::path unlitScene(const fs::path& dir) {
    fs::create_directories(dir);
    std::ofstream(dir / "unlit.usda") << R"(#usda 1.0
(
    defaultPrim = "World"
    upAxis = "Y"
)
def Xform "World"
{
    def Sphere "Ball"
    {
        double radius = 1
    }
}
)";
    return dir / "unlit.usda";
}

const std::vector<std::string> kSmall = {"--frames", "3", "--size", "48x32", "--complexity", "medium"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

TEST(CommandsAgree, RunAndRenderMakeTheSameFramesNamedAlike) {
    const fs::path dir = scratchDir();
    const fs::path scenes = creasedCubeDir(dir / "scenes");
    const std::string cache = (dir / "cache").string();
    RunResult r = robustness::runHeliograph(
        with({"render", (scenes / "creased_cube.usda").string(), "-o", (dir / "render").string(), "--cache", cache},
             kSmall),
        std::chrono::seconds(300));
    ASSERT_EQ(r.status, 0) << describe(r);
    RunResult run = robustness::runHeliograph(
        with({"run", scenes.string(), "--out", (dir / "run").string(), "--cache", cache}, kSmall),
        std::chrono::seconds(300));
    ASSERT_EQ(run.status, 0) << describe(run);
    for (int i = 1; i <= 3; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "frame.%04d.png", i);
        const fs::path a = dir / "render" / name, b = dir / "run" / "creased_cube" / "frames" / name;
        ASSERT_TRUE(fs::exists(a)) << a;
        ASSERT_TRUE(fs::exists(b)) << b;
        EXPECT_EQ(slurp(a), slurp(b)) << name << ": the two commands rendered different frames";
    }
    EXPECT_FALSE(fs::exists(dir / "render" / "frame.0000.png"));
    EXPECT_FALSE(fs::exists(dir / "render" / "frame.0004.png"));
    EXPECT_EQ(slurp(dir / "render" / "contact_sheet.png"), slurp(dir / "run" / "creased_cube" / "contact_sheet.png"));
    // Frame numbers are the published layer's time codes.
    const std::string layer = slurp(dir / "run" / "creased_cube" / "turntable.usda");
    EXPECT_NE(layer.find("startTimeCode = 1\n"), std::string::npos) << layer;
    EXPECT_NE(layer.find("endTimeCode = 3\n"), std::string::npos) << layer;
}

TEST(CommandsAgree, TheStartFrameNumbersTheFramesOfBothCommands) {
    const fs::path dir = scratchDir();
    const fs::path scene = unlitScene(dir / "scenes");
    const std::string cache = (dir / "cache").string();
    RunResult r = robustness::runHeliograph(
        with({"render", scene.string(), "-o", (dir / "render").string(), "--cache", cache, "--start-frame", "101"},
             kSmall),
        std::chrono::seconds(300));
    ASSERT_EQ(r.status, 0) << describe(r);
    for (const char* f : {"frame.0101.png", "frame.0102.png", "frame.0103.png"})
        EXPECT_TRUE(fs::exists(dir / "render" / f)) << f;
    RunResult run = robustness::runHeliograph(with({"run", scene.parent_path().string(), "--out",
                                                    (dir / "run").string(), "--cache", cache, "--start-frame", "7"},
                                                   kSmall),
                                              std::chrono::seconds(300));
    ASSERT_EQ(run.status, 0) << describe(run);
    for (const char* f : {"frame.0007.png", "frame.0009.png"})
        EXPECT_TRUE(fs::exists(dir / "run" / "unlit" / "frames" / f)) << f;
    EXPECT_EQ(slurp(dir / "render" / "frame.0102.png"), slurp(dir / "run" / "unlit" / "frames" / "frame.0008.png"))
        << "the same angle, whatever its number";
}

TEST(CommandsAgree, TheKeyLightIsOnlyForScenesWithNoLightAndNoEnvironment) {
    const fs::path dir = scratchDir();
    const fs::path scenes = creasedCubeDir(dir / "scenes");
    const std::string cache = (dir / "cache").string();
    auto render = [&](const fs::path& scene, const std::string& out, std::vector<std::string> extra) {
        RunResult r = robustness::runHeliograph(
            with(with({"render", scene.string(), "-o", (dir / out).string(), "--cache", cache}, kSmall), extra),
            std::chrono::seconds(300));
        EXPECT_EQ(r.status, 0) << describe(r);
        return slurp(dir / out / "frame.0001.png");
    };
    // Lit by its own DomeLight: no key light unless asked for (the second sun of issue 22).
    const fs::path cube = scenes / "creased_cube.usda";
    const std::string byDefault = render(cube, "dome", {});
    EXPECT_EQ(byDefault, render(cube, "dome_off", {"--no-key-light"}));
    EXPECT_NE(byDefault, render(cube, "dome_on", {"--key-light"}));
    // An environment on the command line: no key light either.
    const std::string sky = render(cube, "sky", {"--sky", "sun=35,120"});
    EXPECT_EQ(sky, render(cube, "sky_off", {"--sky", "sun=35,120", "--no-key-light"}));
    // No light at all: the key light is added.
    const fs::path unlit = unlitScene(dir / "unlit");
    // (Rendered beside the scene's folder, not into it: that holds files Heliograph did not write.)
    const std::string unlitByDefault = render(unlit, "unlit_auto", {});
    EXPECT_EQ(unlitByDefault, render(unlit, "unlit_on", {"--key-light"}));
    EXPECT_NE(unlitByDefault, render(unlit, "unlit_off", {"--no-key-light"}));
}

TEST(CommandsAgree, RunBakesTheCubeSizeBakeAndRenderBake) {
    const fs::path dir = scratchDir();
    const fs::path scenes = creasedCubeDir(dir / "scenes");
    const std::string cache = (dir / "cache").string();
    RunResult b = robustness::runHeliograph({"bake", (scenes / "studio.hdr").string(), "-o", (dir / "bake").string(),
                                             "--cache", cache, "--json", "--no-error-estimate"},
                                            std::chrono::seconds(300));
    ASSERT_EQ(b.status, 0) << describe(b);
    const auto bake = nlohmann::json::parse(b.out);
    RunResult run = robustness::runHeliograph(
        with({"run", scenes.string(), "--out", (dir / "run").string(), "--cache", cache}, kSmall),
        std::chrono::seconds(300));
    ASSERT_EQ(run.status, 0) << describe(run);
    std::ifstream in(dir / "run" / "creased_cube" / "ibl" / "environment.json");
    ASSERT_TRUE(in) << "run publishes the bake's manifest";
    const auto published = nlohmann::json::parse(in);
    EXPECT_EQ(published["parameters"]["cube_size"], bake["parameters"]["cube_size"]);
    EXPECT_EQ(published["parameters"]["lut_size"], bake["parameters"]["lut_size"]);
}

}  // namespace
}  // namespace heliograph::test
