// The asset root as every command applies it (issue 18 item 2, issue 20 items 6 and 14), through
// the real binary on an asset kit laid out as studios lay them out: kit/shots/shot.usda
// references ../geo/geo.usda. The default root of inspect and render is the current directory
// when the scene lies below it, else the scene's folder; of run and plan the directory they read;
// --asset-root DIR (repeatable) and heliograph.json's asset_root replace it; nothing outside is
// read without --allow-outside-root. Small everything: ~5 s on lavapipe.
#include "tests/robustness/bad_files.h"
#include "tests/robustness/refusal.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace heliograph::robustness {
namespace {

namespace fs = std::filesystem;

const char* kTiny = R"({"frames": 1, "size": "16x16", "complexity": "low", "render": {"msaa": 1}})";

struct Kit {
    fs::path top = test::scratchDir();
    fs::path kit = top / "kit";
    fs::path shot = kit / "shots" / "shot.usda";
    fs::path elsewhere = top / "elsewhere";
    std::string cache = (top / "cache").string();
    Kit() {
        fs::create_directories(kit / "geo");
        fs::create_directories(kit / "shots");
        fs::create_directories(elsewhere);
        writeBytes(kit / "geo" / "geo.usda",
                   usda("(\n    defaultPrim = \"Geo\"\n)\ndef Xform \"Geo\" {\n    def Sphere \"Ball\" {\n"
                        "        double radius = 1\n    }\n}\n"));
        writeBytes(shot, usda("(\n    defaultPrim = \"Shot\"\n)\ndef Xform \"Shot\" (\n"
                              "    prepend references = @../geo/geo.usda@\n) {\n}\n"));
    }
    RunResult at(const fs::path& cwd, const std::vector<std::string>& args) const {
        return runHeliograph(args, std::chrono::seconds(300), 0, cwd);
    }
    std::vector<std::string> render(const fs::path& scene, const fs::path& out) const {
        return {"render", scene.string(), "-o", out.string(), "--frames", "1", "--size", "16x16", "--msaa", "1",
                "--cache", cache};
    }
};

void expectOutside(const RunResult& r, const fs::path& file) {
    Diagnostic d = expectRefusal(r, file, Location::Required);
    EXPECT_NE(d.message.find("outside the asset root"), std::string::npos) << d.message;
    EXPECT_NE(d.message.find("--asset-root"), std::string::npos) << d.message;
}

TEST(AssetRootCommands, InspectDefaultsToTheCurrentDirectoryAboveTheScene) {
    Kit k;
    RunResult r = k.at(k.kit, {"inspect", "shots/shot.usda"});
    EXPECT_EQ(r.status, 0) << describe(r);
    EXPECT_NE(r.out.find("Ball"), std::string::npos) << describe(r);
    // From a directory the scene is not below, the root is the scene's folder: ../geo is outside.
    expectOutside(k.at(k.elsewhere, {"inspect", k.shot.string()}), k.shot);
    r = k.at(k.elsewhere, {"inspect", "--asset-root", k.kit.string(), k.shot.string()});
    EXPECT_EQ(r.status, 0) << describe(r);
    // Repeatable: inside any of the roots is inside.
    r = k.at(k.elsewhere, {"inspect", "--asset-root", (k.kit / "shots").string(), "--asset-root",
                           (k.kit / "geo").string(), k.shot.string()});
    EXPECT_EQ(r.status, 0) << describe(r);
    r = k.at(k.elsewhere, {"inspect", "--allow-outside-root", k.shot.string()});
    EXPECT_EQ(r.status, 0) << describe(r);
}

TEST(AssetRootCommands, RenderAppliesTheSameRule) {
    Kit k;
    expectOutside(k.at(k.elsewhere, k.render(k.shot, k.top / "r1")), k.shot);
    EXPECT_FALSE(fs::exists(k.top / "r1"));
    auto args = k.render(k.shot, k.top / "r2");
    args.insert(args.end(), {"--asset-root", k.kit.string()});
    RunResult r = k.at(k.elsewhere, args);
    EXPECT_EQ(r.status, 0) << describe(r);
    EXPECT_TRUE(fs::exists(k.top / "r2" / "frame.0001.png"));
    r = k.at(k.kit, k.render("shots/shot.usda", k.top / "r3"));
    EXPECT_EQ(r.status, 0) << describe(r);
}

TEST(AssetRootCommands, RunRootsAtItsDirectoryOrTheConfiguredRoot) {
    Kit k;
    writeBytes(k.kit / "heliograph.json", kTiny);
    writeBytes(k.kit / "shots" / "heliograph.json", kTiny);
    // run of the shots folder alone: the root is that folder, ../geo is outside it.
    const fs::path out = k.top / "out";
    RunResult r = k.at(k.top, {"run", (k.kit / "shots").string(), "--out", out.string(), "--cache", k.cache});
    EXPECT_EQ(r.status, 2) << describe(r);
    EXPECT_NE(r.out.find("outside the asset root"), std::string::npos) << describe(r);
    r = k.at(k.top, {"plan", (k.kit / "shots").string(), "--out", out.string(), "--cache", k.cache});
    EXPECT_NE(r.out.find("outside the asset root"), std::string::npos) << describe(r);
    r = k.at(k.top, {"run", (k.kit / "shots").string(), "--out", out.string(), "--cache", k.cache, "--asset-root",
                     k.kit.string()});
    EXPECT_EQ(r.status, 0) << describe(r);
    EXPECT_TRUE(fs::exists(out / "shot" / "frames" / "frame.0001.png"));
    // heliograph.json's asset_root, relative to the directory, does the same.
    writeBytes(k.kit / "shots" / "heliograph.json",
               R"({"frames": 1, "size": "16x16", "complexity": "low", "render": {"msaa": 1}, "asset_root": ".."})");
    r = k.at(k.top, {"run", (k.kit / "shots").string(), "--out", (k.top / "out2").string(), "--cache", k.cache});
    EXPECT_EQ(r.status, 0) << describe(r);
    // The published turntable.usda opens where the run was made from (it references the scene).
    r = k.at(k.kit, {"run", ".", "--out", "renders", "--cache", k.cache, "--only", "shots/shot.usda"});
    EXPECT_EQ(r.status, 0) << describe(r);
    r = k.at(k.kit, {"inspect", "renders/shot/turntable.usda"});
    EXPECT_EQ(r.status, 0) << describe(r);
    EXPECT_NE(r.out.find("Ball"), std::string::npos) << describe(r);
}

TEST(AssetRootCommands, ABadRootIsOneLineExitTwo) {
    Kit k;
    const fs::path missing = k.top / "no-such-dir";
    expectRefusal(k.at(k.top, {"inspect", "--asset-root", missing.string(), k.shot.string()}), missing);
    auto args = k.render(k.shot, k.top / "r");
    args.insert(args.end(), {"--asset-root", missing.string()});
    expectRefusal(k.at(k.top, args), missing);
    expectRefusal(k.at(k.top, {"run", k.kit.string(), "--out", (k.top / "o").string(), "--cache", k.cache,
                               "--asset-root", missing.string()}),
                  missing);
    writeBytes(k.kit / "heliograph.json", R"({"frames": 1,
  "asset_root": "../no-such-dir"})");
    Diagnostic d = expectRefusal(
        k.at(k.top, {"plan", k.kit.string(), "--out", (k.top / "o").string(), "--cache", k.cache}),
        k.kit / "heliograph.json", Location::Required);
    EXPECT_EQ(d.line, 2) << d.message;
    EXPECT_NE(d.message.find("asset_root"), std::string::npos) << d.message;
}

TEST(AssetRootCommands, VariantOfASetNobodyHasIsRefused) {
    Kit k;
    const fs::path scene = k.kit / "variants.usda";
    writeBytes(scene, usda("def Xform \"A\" (\n    variantSets = \"shape\"\n    variants = {\n"
                           "        string shape = \"round\"\n    }\n) {\n    variantSet \"shape\" = {\n"
                           "        \"round\" {\n            def Sphere \"S\" {\n            }\n        }\n"
                           "        \"square\" {\n            def Cube \"C\" {\n            }\n        }\n    }\n}\n"));
    Diagnostic d = expectInspectRefuses(scene, Location::Optional, {"--variant", "shap=square"});
    EXPECT_NE(d.message.find("did you mean 'shape'?"), std::string::npos) << d.message;
    d = expectInspectRefuses(scene, Location::Optional, {"--variant", "shape=squar"});
    EXPECT_NE(d.message.find("did you mean 'square'?"), std::string::npos) << d.message;
    d = expectInspectRefuses(k.shot, Location::Optional, {"--variant", "shape=square", "--asset-root", k.kit.string()});
    EXPECT_NE(d.message.find("no variant sets"), std::string::npos) << d.message;
    RunResult r = runHeliograph({"inspect", "--variant", "shape=square", scene.string()});
    EXPECT_EQ(r.status, 0) << describe(r);
    EXPECT_NE(r.out.find("Cube"), std::string::npos) << describe(r);
    // render refuses it the same way, before any frame.
    auto args = k.render(scene, k.top / "rv");
    args.insert(args.end(), {"--variant", "shap=square"});
    expectRefusal(runHeliograph(args), scene);
    EXPECT_FALSE(fs::exists(k.top / "rv"));
}

}  // namespace
}  // namespace heliograph::robustness
