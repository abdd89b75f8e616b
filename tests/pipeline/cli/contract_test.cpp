// The command-line contract (issue 20), each reproduction as a user ran it, through the binary:
// outputs that are ours, runs that do not collide, one validation for every command, messages
// and config that say what they do, keys that cover what each stage reads.
#include "pipeline/engine/file_lock.h"
#include "tests/robustness/cli_runner.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace heliograph::test {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using robustness::describe;
using robustness::RunResult;

const fs::path kShowroom = fs::path(HELIOGRAPH_SOURCE_DIR) / "examples" / "showroom";
// Small everything: a run of one scene takes a few seconds on lavapipe.
const char* kConfig = R"({"frames": 2, "size": "16x16", "complexity": "low",
  "bake": {"cube_size": 8, "lut_size": 16, "lut_samples": 8, "irradiance_samples": 64, "prefilter_samples": 32},
  "render": {"msaa": 1}})";

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void write(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
}

std::string sphere(const std::string& extra = "") {
    return "#usda 1.0\n(\n    defaultPrim = \"World\"\n    metersPerUnit = 1\n)\ndef Xform \"World\"\n{\n"
           "    def Sphere \"Ball\"\n    {\n        double radius = 1\n    }\n" + extra + "}\n";
}

RunResult heliograph(const std::vector<std::string>& args) {
    return robustness::runHeliograph(args, std::chrono::seconds(300));
}

struct Contract : ::testing::Test {
    fs::path root = scratchDir();
    fs::path dir = root / "assets";
    std::string cache = (root / "cache").string();
    void SetUp() override {
        write(dir / "heliograph.json", kConfig);
        write(dir / "ball.usda", sphere());
    }
    RunResult run(const fs::path& out, std::vector<std::string> extra = {}) {
        std::vector<std::string> args = {"run", dir.string(), "--out", out.string(), "--cache", cache, "--json"};
        args.insert(args.end(), extra.begin(), extra.end());
        return heliograph(args);
    }
    static void expectRefusal(const RunResult& r, const std::string& mentions) {
        EXPECT_EQ(r.status, 2) << describe(r);
        EXPECT_EQ(r.errLines().size(), 1u) << describe(r);
        EXPECT_EQ(r.err.rfind("heliograph: error: ", 0), 0u) << r.err;
        EXPECT_NE(r.err.find(mentions), std::string::npos) << describe(r);
    }
};

// 1. Outputs, wherever they are, are never scenes.
TEST_F(Contract, ASecondRunNeverTakesEarlierOutputsForScenes) {
    ASSERT_EQ(run(dir / "renders").status, 0);
    RunResult second = run(dir / "myrenders");
    ASSERT_EQ(second.status, 0) << describe(second);
    json r = json::parse(second.out);
    EXPECT_EQ(r["summary"]["scenes"], 1) << r["scenes"].dump(1);
    bool saidSo = false;
    for (const auto& n : r["not_scenes"]) saidSo |= n["reason"].get<std::string>().find("Heliograph") != std::string::npos;
    EXPECT_TRUE(saidSo) << r["not_scenes"].dump(1);
}

// 2. Two scenes of one stem get a folder each.
TEST_F(Contract, ScenesSharingAStemGetAFolderEach) {
    fs::copy(kShowroom / "beacon.gltf", dir / "ball.gltf");
    for (const auto& e : fs::directory_iterator(kShowroom))
        if (e.path().extension() == ".bin") fs::copy(e.path(), dir / e.path().filename());
    RunResult r = run(root / "out");
    ASSERT_EQ(r.status, 0) << describe(r);
    EXPECT_TRUE(fs::exists(root / "out" / "ball_usda" / "turntable.usda"));
    EXPECT_TRUE(fs::exists(root / "out" / "ball_gltf" / "turntable.usda"));
}

// 3. A second run into an OUT being written is refused.
TEST_F(Contract, TwoRunsIntoOneOutDoNotMix) {
    fs::create_directories(root / "out");
    auto held = engine::FileLock::acquire(root / "out" / ".heliograph-run.lock", engine::FileLock::Mode::Exclusive);
    expectRefusal(run(root / "out"), "another heliograph run");
}

// 4. Outputs of scenes that are gone are listed as stale, and --prune removes them.
TEST_F(Contract, StaleOutputsAreListedThenPruned) {
    write(dir / "gone.usda", sphere());
    ASSERT_EQ(run(root / "out").status, 0);
    fs::remove(dir / "gone.usda");
    RunResult r = run(root / "out");
    ASSERT_EQ(r.status, 0) << describe(r);
    json report = json::parse(r.out);
    ASSERT_EQ(report["stale"].size(), 1u) << report.dump(1);
    EXPECT_EQ(report["stale"][0]["stem"], "gone");
    EXPECT_TRUE(fs::exists(root / "out" / "gone"));
    RunResult plan = heliograph({"plan", dir.string(), "--out", (root / "out").string(), "--cache", cache});
    EXPECT_NE(plan.out.find("stale outputs"), std::string::npos) << plan.out;
    EXPECT_NE(slurp(root / "out" / "index.html").find("stale"), std::string::npos);
    ASSERT_EQ(run(root / "out", {"--prune"}).status, 0);
    EXPECT_FALSE(fs::exists(root / "out" / "gone"));
    EXPECT_TRUE(fs::exists(root / "out" / "ball"));
}

// 5 (and issue 21's 0b). A user's files are never replaced.
TEST_F(Contract, OutputsNeverReplaceWhatIsNotOurs) {
    write(root / "notes.txt", "mine");
    expectRefusal(heliograph({"render", (dir / "ball.usda").string(), "-o", (root / "notes.txt").string(), "--cache",
                              cache, "--frames", "1", "--size", "16x16"}),
                  "is a file");
    expectRefusal(heliograph({"bake", "--sky", "sun=35,120", "-o", (root / "notes.txt").string(), "--cache", cache}),
                  "is a file");
    EXPECT_EQ(slurp(root / "notes.txt"), "mine");
    expectRefusal(heliograph({"render", (dir / "ball.usda").string(), "-o", (root / "notes.txt" / "out").string(),
                              "--cache", cache}),
                  "is a file");
    // A directory holding a user's files (a subfolder too) is refused, and left as it was.
    write(root / "mine" / "precious.txt", "keep");
    write(root / "mine" / "sub" / "keep.txt", "keep");
    expectRefusal(heliograph({"render", (dir / "ball.usda").string(), "-o", (root / "mine").string(), "--cache", cache,
                              "--frames", "1", "--size", "16x16"}),
                  "did not write");
    expectRefusal(heliograph({"bake", "--sky", "sun=35,120", "-o", (root / "mine").string(), "--cache", cache,
                              "--cube-size", "8", "--lut-size", "16"}),
                  "did not write");
    EXPECT_EQ(slurp(root / "mine" / "sub" / "keep.txt"), "keep");
    // An earlier output of ours is replaced; --force replaces anything.
    const std::vector<std::string> small = {"--frames", "1", "--size", "16x16", "--cache", cache};
    auto render = [&](const fs::path& out, std::vector<std::string> extra = {}) {
        std::vector<std::string> a = {"render", (dir / "ball.usda").string(), "-o", out.string()};
        a.insert(a.end(), small.begin(), small.end());
        a.insert(a.end(), extra.begin(), extra.end());
        return heliograph(a);
    };
    ASSERT_EQ(render(root / "ours").status, 0);
    EXPECT_EQ(render(root / "ours").status, 0) << "an earlier render is ours to replace";
    EXPECT_EQ(render(root / "mine", {"--force"}).status, 0);
    EXPECT_FALSE(fs::exists(root / "mine" / "precious.txt"));
    // The current directory is never replaced.
    expectRefusal(render("."), "current directory");
}

// 6 and 7. What run publishes opens with one light, the source's units, and the products bake writes.
TEST_F(Contract, PublishedLayersHoldOneDomeLightAndBakesProducts) {
    fs::copy(kShowroom / "studio.hdr", dir / "studio.hdr");
    write(dir / "domed.usda",
          sphere("    def DomeLight \"Sky\"\n    {\n        asset inputs:texture:file = @./studio.hdr@\n    }\n"));
    RunResult r = run(root / "out");
    ASSERT_EQ(r.status, 0) << describe(r);
    const std::string lighting = slurp(root / "out" / "domed" / "lighting.usda");
    EXPECT_EQ(lighting.find("DomeLight"), std::string::npos) << "the asset's DomeLight lights it\n" << lighting;
    EXPECT_NE(slurp(root / "out" / "ball" / "lighting.usda").find("DomeLight"), std::string::npos);
    EXPECT_NE(slurp(root / "out" / "domed" / "turntable.usda").find("metersPerUnit = 1\n"), std::string::npos);
    for (const char* f : {"environment.ktx2", "irradiance.ktx2", "prefiltered.ktx2", "brdf_lut.ktx2", "environment.json"})
        EXPECT_TRUE(fs::exists(root / "out" / "domed" / "ibl" / f)) << f;
    std::ifstream in(root / "out" / "domed" / "ibl" / "environment.json");
    json m = json::parse(in);
    EXPECT_EQ(m["products"]["environment"]["format"], "R16G16B16A16_SFLOAT") << "no value beyond half range";
}

// 8. A published file damaged in place (same size) is published again, not "already in place".
TEST_F(Contract, AFileCorruptedInPlaceIsRepublished) {
    ASSERT_EQ(run(root / "out").status, 0);
    const fs::path frame = root / "out" / "ball" / "frames" / "frame.0001.png";
    const std::string before = slurp(frame);
    std::string damaged = before;
    damaged[damaged.size() / 2] ^= 0x5a;
    write(frame, damaged);
    RunResult r = run(root / "out");
    ASSERT_EQ(r.status, 0) << describe(r);
    EXPECT_EQ(slurp(frame), before);
}

// 9. index.html links are URL-encoded; ok scenes are "ok".
TEST_F(Contract, IndexLinksAreEncoded) {
    write(dir / "pct%20.usda", sphere());
    write(dir / "a#b.usda", sphere());
    ASSERT_EQ(run(root / "out").status, 0);
    const std::string html = slurp(root / "out" / "index.html");
    EXPECT_NE(html.find("href=\"pct%2520/turntable.usda\""), std::string::npos) << html;
    EXPECT_NE(html.find("src=\"a%23b/contact_sheet.png\""), std::string::npos) << html;
    EXPECT_EQ(html.find("<small class=\"cached\">ok"), std::string::npos);
}

// 10 and 11. User mistakes: one line, exit 2, before any work, the same rule in every command.
TEST_F(Contract, EveryCommandValidatesTheSameWay) {
    const std::string scene = (dir / "ball.usda").string(), out = (root / "x").string();
    expectRefusal(heliograph({"render", scene, "-o", out, "--device", "99", "--cache", cache}), "--device");
    expectRefusal(heliograph({"doctor", "--device", "5"}), "--device");
    setenv("HELIOGRAPH_DEVICE", "bogus", 1);
    RunResult env = heliograph({"doctor"});
    unsetenv("HELIOGRAPH_DEVICE");
    expectRefusal(env, "HELIOGRAPH_DEVICE");
    for (const char* cmd : {"run", "plan"}) {
        expectRefusal(heliograph({cmd, dir.string(), "--out", out, "--cache", cache, "--cube-size", "3"}), "--cube-size");
        expectRefusal(heliograph({cmd, dir.string(), "--out", out, "--cache", cache, "--cube-size", "0"}), "--cube-size");
        expectRefusal(heliograph({cmd, dir.string(), "--out", out, "--cache", cache, "--frames", "0"}), "--frames");
    }
    expectRefusal(heliograph({"bake", "--sky", "sun=35,120", "-o", out, "--cube-size", "3"}), "--cube-size");
    expectRefusal(heliograph({"render", scene, "-o", out, "--frames", "0"}), "--frames");
    for (const char* bad : {"inf", "nan"})
        expectRefusal(heliograph({"bake", "--sky", "sun=35,120", "-o", out, "--rotate", bad}), "--rotate");
    EXPECT_FALSE(fs::exists(out));
    // A clamped --mips is said.
    RunResult mips = heliograph({"bake", "--sky", "sun=35,120", "-o", out, "--cache", cache, "--cube-size", "8",
                                 "--lut-size", "16", "--mips", "12", "--no-error-estimate"});
    EXPECT_EQ(mips.status, 0) << describe(mips);
    EXPECT_NE(mips.err.find("heliograph: warning: --mips 12"), std::string::npos) << mips.err;
}

// 12. heliograph.json: unknown keys refused (with a suggestion), errors name file, line:column and key.
TEST_F(Contract, TheConfigSaysWhatIsWrongAndWhere) {
    auto withConfig = [&](const std::string& text) {
        write(dir / "heliograph.json", text);
        return run(root / "out");
    };
    expectRefusal(withConfig("{\"frams\": 3}"), "did you mean \"frames\"");
    expectRefusal(withConfig("{\n  \"shading\": \"seed\"\n}"), "did you mean \"render.shading\"");
    RunResult comma = withConfig("{\n  \"frames\": 3,\n}\n");
    expectRefusal(comma, "heliograph.json:3:");
    RunResult type = withConfig("{\n  \"frames\": \"three\"\n}");
    expectRefusal(type, "\"frames\"");
    EXPECT_NE(type.err.find("heliograph.json:2:3"), std::string::npos) << type.err;
    EXPECT_EQ(type.err.find("json.exception"), std::string::npos) << type.err;
}

// 13 and 14. Help and small messages say what the code does.
TEST_F(Contract, HelpAndMessagesSayWhatTheCodeDoes) {
    RunResult help = heliograph({"bake", "--help"});
    EXPECT_NE(help.out.find("hybrid (exact sums"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("16^2 mip; default"), std::string::npos) << help.out;
    EXPECT_NE(heliograph({"render", "--help"}).out.find("object (default)"), std::string::npos);
    expectRefusal(heliograph({"bogus"}), "unknown command 'bogus'");
    expectRefusal(heliograph({"cache", "--cache", cache, "gc", "--max-size", "abc"}), "--max-size: expected a size");
    const fs::path nowhere = root / "NONEXISTENT";
    expectRefusal(heliograph({"cache", "--cache", nowhere.string(), "stats"}), "not a directory");
    EXPECT_FALSE(fs::exists(nowhere));
}

// 15. What is ignored is said: a second DomeLight, unsupported glTF extensions, NEAREST filters;
// a required extension we lack refuses the file (glTF 2.0).
TEST_F(Contract, WhatIsIgnoredIsSaid) {
    fs::copy(kShowroom / "studio.hdr", dir / "studio.hdr");
    write(dir / "two_domes.usda",
          sphere("    def DomeLight \"A\"\n    {\n        asset inputs:texture:file = @./studio.hdr@\n    }\n"
                 "    def DomeLight \"B\"\n    {\n    }\n"));
    RunResult r = heliograph({"render", (dir / "two_domes.usda").string(), "-o", (root / "r").string(), "--cache",
                              cache, "--frames", "1", "--size", "16x16"});
    ASSERT_EQ(r.status, 0) << describe(r);
    EXPECT_NE(r.err.find("heliograph: warning:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("is ignored"), std::string::npos) << r.err;
    const std::string tri = R"("buffers":[{"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA","byteLength":36}],
      "bufferViews":[{"buffer":0,"byteLength":36}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}],"scene":0)";
    write(root / "required.gltf", "{\"asset\":{\"version\":\"2.0\"},\"extensionsUsed\":[\"EXT_unknown\"],"
                                  "\"extensionsRequired\":[\"EXT_unknown\"]," + tri + "}");
    expectRefusal(heliograph({"inspect", (root / "required.gltf").string()}), "EXT_unknown");
    write(root / "used.gltf", "{\"asset\":{\"version\":\"2.0\"},\"extensionsUsed\":[\"KHR_materials_clearcoat\"],"
                              "\"samplers\":[{\"magFilter\":9728}]," + tri + "}");
    RunResult used = heliograph({"inspect", (root / "used.gltf").string(), "--json"});
    EXPECT_EQ(used.status, 0) << describe(used);
    EXPECT_NE((used.out + used.err).find("KHR_materials_clearcoat is not supported"), std::string::npos) << describe(used);
    EXPECT_NE((used.out + used.err).find("NEAREST"), std::string::npos) << describe(used);
}

// 16. Keys cover what a stage reads and no more: a comment re-imports but renders nothing again.
TEST_F(Contract, ACommentOrARenameRerendersNothing) {
    ASSERT_EQ(run(root / "out").status, 0);
    write(dir / "ball.usda", sphere() + "# a comment changes no composed value\n");
    RunResult r = run(root / "out");
    ASSERT_EQ(r.status, 0) << describe(r);
    for (const auto& st : json::parse(r.out)["stages"]) {
        if (st["stage"] == "Import") {
            EXPECT_EQ(st["status"], "ran") << st.dump();
        }
        if (st["stage"] == "RenderScene") {
            EXPECT_NE(st["status"], "ran") << st.dump();
        }
    }
    fs::rename(dir / "ball.usda", dir / "renamed.usda");
    RunResult renamed = run(root / "out");
    ASSERT_EQ(renamed.status, 0) << describe(renamed);
    for (const auto& st : json::parse(renamed.out)["stages"]) {
        if (st["stage"] == "RenderScene") {
            EXPECT_NE(st["status"], "ran") << st.dump();
        }
    }
}

// run --only: the named scenes alone, planned the same way; unknown names are one line, exit 2;
// --only runs share OUT (each locking its scenes) and leave OUT's report and index to a full run.
TEST_F(Contract, RunOnlyTheNamedScenes) {
    write(dir / "sub" / "cube.usda", sphere());
    const fs::path out = root / "out";
    RunResult r = run(out, {"--only", "ball"});
    ASSERT_EQ(r.status, 0) << describe(r);
    json report = json::parse(r.out);
    ASSERT_EQ(report["scenes"].size(), 1u) << report.dump(1);
    EXPECT_EQ(report["scenes"][0]["stem"], "ball");
    EXPECT_EQ(report["only"], json::array({"ball"}));
    EXPECT_TRUE(fs::exists(out / "ball" / "frames" / "frame.0001.png"));
    EXPECT_FALSE(fs::exists(out / "cube"));
    EXPECT_FALSE(fs::exists(out / "report.json")) << "OUT's report describes every scene";
    EXPECT_FALSE(fs::exists(out / "index.html"));
    // By path relative to DIR, while another --only run holds OUT (shared): ball is not stale.
    {
        auto other = engine::FileLock::acquire(out / ".heliograph-run.lock", engine::FileLock::Mode::Shared);
        RunResult cube = run(out, {"--only", "sub/cube.usda"});
        ASSERT_EQ(cube.status, 0) << describe(cube);
        EXPECT_TRUE(json::parse(cube.out)["stale"].empty()) << cube.out;
        expectRefusal(run(out), "another heliograph run");
    }
    EXPECT_TRUE(fs::exists(out / "cube" / "turntable.usda"));
    {
        auto writing = engine::FileLock::acquire(out / ".heliograph-locks" / "ball.lock", engine::FileLock::Mode::Exclusive);
        expectRefusal(run(out, {"--only", "cube,ball"}), "ball is being written by another heliograph run");
    }
    // The planner is the same: plan --only lists the one scene, and a full run then has nothing to render.
    RunResult plan = heliograph({"plan", dir.string(), "--out", out.string(), "--cache", cache, "--only", "cube"});
    ASSERT_EQ(plan.status, 0) << describe(plan);
    EXPECT_NE(plan.out.find("scenes in " + dir.string() + " (1, --only cube)"), std::string::npos) << plan.out;
    RunResult all = run(out);
    ASSERT_EQ(all.status, 0) << describe(all);
    for (const auto& st : json::parse(all.out)["stages"]) EXPECT_NE(st["status"], "ran") << st.dump();
    EXPECT_TRUE(fs::exists(out / "report.json"));
    // Names that name no scene.
    expectRefusal(run(out, {"--only", "bal"}), "no scene 'bal' in " + dir.string() + " (did you mean 'ball'?)");
    expectRefusal(run(out, {"--only", "ball,nothing_like_it"}), "no scene 'nothing_like_it'");
    expectRefusal(heliograph({"plan", dir.string(), "--out", out.string(), "--cache", cache, "--only", "bal"}),
                  "--only");
}

}  // namespace
}  // namespace heliograph::test
