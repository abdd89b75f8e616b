// The incremental behaviour of `heliograph run`, in-process on small generated scenes (32x32,
// 2 frames, 16^2 cubes, a 32^2 LUT): what reruns after each kind of change, and nothing more.
#include "pipeline/core/atomic_file.h"
#include "pipeline/turntable/discovery.h"
#include "pipeline/turntable/turntable_run.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <map>

namespace heliograph::turntable {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

void write(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    writeFileAtomic(p, text);
}

// A 16x8 Radiance HDR: a gradient with a bright patch whose brightness `seed` changes.
void writeHdr(const fs::path& p, float seed) {
    std::string out = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 8 +X 16\n";
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 16; ++x) {
            float v = 0.2f + 0.1f * float(7 - y) + ((x == 4 && y == 2) ? seed : 0.0f);
            int e;
            float f = std::frexp(v, &e) * 256.0f / v;
            unsigned char c = static_cast<unsigned char>(v * f);
            out += std::string{char(c), char(c), char(c), char(e + 128)};
        }
    write(p, out);
}

std::string sphereScene(const std::string& dome, double metallic = 0.0) {
    std::string s = "#usda 1.0\n(\n    defaultPrim = \"World\"\n)\n\ndef Xform \"World\"\n{\n";
    s += "    def Material \"M\"\n    {\n        token outputs:surface.connect = </World/M/S.outputs:surface>\n"
         "        def Shader \"S\"\n        {\n            uniform token info:id = \"UsdPreviewSurface\"\n"
         "            float inputs:metallic = " + std::to_string(metallic) + "\n            token outputs:surface\n        }\n    }\n";
    s += "    def Sphere \"Ball\" (\n        prepend apiSchemas = [\"MaterialBindingAPI\"]\n    )\n    {\n"
         "        rel material:binding = </World/M>\n    }\n";
    if (!dome.empty())
        s += "    def DomeLight \"Dome\"\n    {\n        asset inputs:texture:file = @" + dome + "@\n    }\n";
    return s + "}\n";
}

std::string cageLayer(double height) {
    char pts[512];
    std::snprintf(pts, sizeof pts,
                  "(-0.5, -0.5, 0.5), (0.5, -0.5, 0.5), (-0.5, %.3f, 0.5), (0.5, %.3f, 0.5), (-0.5, %.3f, -0.5), "
                  "(0.5, %.3f, -0.5), (-0.5, -0.5, -0.5), (0.5, -0.5, -0.5)",
                  height, height, height, height);
    return std::string("#usda 1.0\n(\n    defaultPrim = \"Cage\"\n)\n\ndef Mesh \"Cage\"\n{\n    point3f[] points = [") + pts +
           "]\n    int[] faceVertexCounts = [4, 4, 4, 4, 4, 4]\n"
           "    int[] faceVertexIndices = [0, 1, 3, 2, 2, 3, 5, 4, 4, 5, 7, 6, 6, 7, 1, 0, 1, 7, 5, 3, 6, 0, 2, 4]\n"
           "    int[] creaseIndices = [2, 3]\n    int[] creaseLengths = [2]\n    float[] creaseSharpnesses = [10]\n}\n";
}

std::string cubeScene() {
    return "#usda 1.0\n(\n    defaultPrim = \"World\"\n)\n\ndef Xform \"World\"\n{\n"
           "    def \"Cube\" (\n        prepend references = @./cages/cage.usda@\n    )\n    {\n    }\n"
           "    def DomeLight \"Dome\"\n    {\n        asset inputs:texture:file = @./a.hdr@\n    }\n}\n";
}

struct Fixture : ::testing::Test {
    fs::path root = test::scratchDir();
    fs::path assets = root / "assets";
    TurntableOptions options;

    void SetUp() override {
        writeHdr(assets / "a.hdr", 5.0f);
        writeHdr(assets / "b.hdr", 3.0f);
        write(assets / "ball_a.usda", sphereScene("./a.hdr"));
        write(assets / "cube_a.usda", cubeScene());
        write(assets / "cages" / "cage.usda", cageLayer(0.5));
        write(assets / "ball_b.usda", sphereScene("./b.hdr"));
        write(assets / "ball_sky.usda", sphereScene(""));
        write(assets / "heliograph.json",
              R"({"frames": 2, "size": "32x32", "complexity": "low",
                  "environment": {"sky": "sun=40,30 intensity=200"},
                  "bake": {"cube_size": 16, "lut_size": 32, "irradiance_samples": 256, "prefilter_samples": 64},
                  "render": {"msaa": 1}})");
        options.dir = assets;
        options.out = root / "out";
        options.cache = root / "cache";
        options.jobs = 2;
    }

    json run() {
        auto r = runTurntables(options);
        EXPECT_EQ(r.exitStatus, 0) << r.report.dump(1);
        return r.report;
    }
};

// (stage, scene-or-environment) -> status; shared nodes are listed under each of their scenes.
std::multimap<std::string, std::string> statuses(const json& report, const std::string& status) {
    std::multimap<std::string, std::string> out;
    for (const auto& st : report["stages"]) {
        if (st["status"] != status) continue;
        std::string who = st.value("environment", "");
        if (who.empty() && st.contains("scene")) who = st["scene"];
        out.emplace(st["stage"], who);
    }
    return out;
}

int count(const json& report, const std::string& stage, const std::string& status) {
    int n = 0;
    for (const auto& st : report["stages"]) n += st["stage"] == stage && st["status"] == status;
    return n;
}

std::set<std::string> scenesRan(const json& report, const std::string& stage) {
    std::set<std::string> out;
    for (const auto& st : report["stages"])
        if (st["stage"] == stage && st["status"] == "ran") out.insert(st.value("scene", "?"));
    return out;
}

TEST_F(Fixture, ColdRunThenNoOpRunRunsNoStageAndCreatesNoDevice) {
    json cold = run();
    EXPECT_EQ(cold["summary"]["scenes_ok"], 4);
    EXPECT_EQ(count(cold, "LoadEnvironment", "ran"), 2) << "a.hdr and b.hdr, each once";
    EXPECT_EQ(count(cold, "SkyLight", "ran"), 1);
    EXPECT_EQ(count(cold, "BrdfLut", "ran"), 1) << "one LUT shared by every environment";
    EXPECT_TRUE(cold["gpu_device_created"]);
    for (const char* f : {"frames/frame.0001.png", "frames/frame.0002.png", "contact_sheet.png", "turntable.usda",
                          "lighting.usda", "ibl/radiance.exr"})
        EXPECT_TRUE(fs::exists(options.out / "ball_a" / f)) << f;
    EXPECT_TRUE(fs::exists(options.out / "report.json"));
    EXPECT_TRUE(fs::exists(options.out / "index.html"));

    json noop = run();
    EXPECT_EQ(noop["summary"]["ran"], 0) << noop["stages"].dump(1);
    EXPECT_FALSE(noop["gpu_device_created"]);
    EXPECT_EQ(noop["files_hashed"], 0) << "nothing changed: nothing is even read";
    for (const auto& st : noop["stages"]) {
        ASSERT_TRUE(st.contains("stage") && st.contains("status") && st.contains("reason") && st.contains("seconds"));
        EXPECT_TRUE(st.contains("scene") || st.contains("scenes") || st.contains("environment")) << st.dump();
    }
}

TEST_F(Fixture, TouchedButUnchangedFileCostsOneRehashAndRerunsNothing) {
    run();
    fs::last_write_time(assets / "a.hdr", fs::last_write_time(assets / "a.hdr") + std::chrono::seconds(5));
    json r = run();
    EXPECT_EQ(r["files_hashed"], 1);
    EXPECT_EQ(r["summary"]["ran"], 0);
    EXPECT_FALSE(r["gpu_device_created"]);
}

TEST_F(Fixture, ChangingAnHdrRebakesItOnceAndRerendersExactlyItsScenes) {
    run();
    writeHdr(assets / "a.hdr", 9.0f);
    json r = run();
    EXPECT_EQ(count(r, "LoadEnvironment", "ran"), 1);
    EXPECT_EQ(count(r, "SkyLight", "ran"), 0);
    EXPECT_EQ(count(r, "BrdfLut", "ran"), 0);
    EXPECT_EQ(count(r, "Import", "ran"), 0) << "an image is not a layer: no re-import";
    EXPECT_EQ(scenesRan(r, "RenderScene"), (std::set<std::string>{"ball_a", "cube_a"}));
    EXPECT_EQ(scenesRan(r, "Publish"), (std::set<std::string>{"ball_a", "cube_a"}));
}

TEST_F(Fixture, ChangingAMeshReimportsOnlyThatSceneAndBakesNothing) {
    run();
    write(assets / "cages" / "cage.usda", cageLayer(0.8));
    json r = run();
    EXPECT_EQ(scenesRan(r, "Import"), (std::set<std::string>{"cube_a"}));
    EXPECT_EQ(scenesRan(r, "RenderScene"), (std::set<std::string>{"cube_a"}));
    for (const char* bake : {"LoadEnvironment", "SkyLight", "BrdfLut"}) EXPECT_EQ(count(r, bake, "ran"), 0) << bake;
}

TEST_F(Fixture, ChangingFramesOrSizeRerunsOnlyRenders) {
    run();
    for (int pass = 0; pass < 2; ++pass) {
        if (pass == 0) options.frames = 3;
        else options.size = "24x24";
        json r = run();
        EXPECT_EQ(scenesRan(r, "RenderScene").size(), 4u);
        for (const char* s : {"Import", "LoadEnvironment", "SkyLight", "BrdfLut"})
            EXPECT_EQ(count(r, s, "ran"), 0) << s;
    }
    EXPECT_TRUE(fs::exists(options.out / "ball_a" / "frames" / "frame.0003.png"));
}

TEST_F(Fixture, TheBrdfLutIsBakedOncePerParametersAndReusedAcrossRuns) {
    json first = run();
    EXPECT_EQ(count(first, "BrdfLut", "ran"), 1);
    // A new environment and a new output directory: everything downstream reruns, not the LUT.
    writeHdr(assets / "c.hdr", 2.0f);
    write(assets / "ball_c.usda", sphereScene("./c.hdr"));
    options.out = root / "out2";
    json second = run();
    EXPECT_EQ(count(second, "LoadEnvironment", "ran"), 1);
    EXPECT_EQ(count(second, "BrdfLut", "ran"), 0);
    EXPECT_EQ(count(second, "BrdfLut", "cached"), 1);
}

TEST_F(Fixture, ADamagedCacheEntryIsReportedAndRebuiltNeverUsed) {
    json first = run();
    // Damage every RenderScene artifact's first frame, then publish elsewhere: Publish must read them.
    for (const auto& st : first["stages"]) {
        if (st["stage"] != "RenderScene") continue;
        std::string key = st["key"];
        fs::path f = options.cache / "objects" / key.substr(0, 2) / key / "frames" / "frame.0001.png";
        std::fstream io(f, std::ios::in | std::ios::out | std::ios::binary);
        io.seekp(40);
        io.put('\x5a');
    }
    options.out = root / "out2";
    json r = run();
    EXPECT_EQ(count(r, "RenderScene", "ran"), 4);
    int warnings = 0;
    for (const auto& st : r["stages"]) warnings += st.contains("warnings");
    EXPECT_GE(warnings, 4);
}

TEST_F(Fixture, ABrokenSceneFailsAloneWithStatus2) {
    write(assets / "broken.usda", "#usda 1.0\ndef Xform \"World\" {\n  def Mesh \"M\" { point3f[] points = [(0, 0 }\n");
    auto r = runTurntables(options);
    EXPECT_EQ(r.exitStatus, 2) << "bad input only";
    EXPECT_EQ(r.report["summary"]["scenes_failed"], 1);
    EXPECT_EQ(r.report["summary"]["scenes_ok"], 4);
    for (const auto& s : r.report["scenes"])
        if (s["stem"] == "broken") EXPECT_NE(s["error"].get<std::string>().find("broken.usda"), std::string::npos);
    EXPECT_TRUE(fs::exists(options.out / "ball_a" / "turntable.usda"));
}

TEST_F(Fixture, PlanLeavesOutWhatScenesDoNotNeed) {
    // Constant ambient: no dome, no --env, no default environment.
    fs::remove(assets / "heliograph.json");
    write(assets / "heliograph.json", R"({"frames": 2, "size": "32x32", "bake": {"cube_size": 16, "lut_size": 32}})");
    write(assets / "gold.usda", sphereScene("./b.hdr", 1.0));
    fs::remove(assets / "ball_b.usda");
    options.plan = true;
    auto r = runTurntables(options).report;
    auto left = statuses(r, "left-out");
    auto has = [&](const std::string& stage, const std::string& who) {
        auto [a, b] = left.equal_range(stage);
        for (auto it = a; it != b; ++it)
            if (it->second == who) return true;
        return false;
    };
    EXPECT_TRUE(has("Bake", "ball_sky")) << "constant ambient: no bake at all";
    EXPECT_TRUE(has("Subdivide", "ball_a")) << "spheres do not subdivide";
    EXPECT_FALSE(has("Subdivide", "cube_a"));
    EXPECT_TRUE(has("IrradiancePass", "b.hdr")) << "gold is fully metallic";
    EXPECT_TRUE(has("DecodeTextures", "ball_a"));
    EXPECT_TRUE(has("Tangents", "ball_a"));
    EXPECT_TRUE(has("ShadowPass", "ball_a")) << "lit by its dome: no direct light";
    EXPECT_FALSE(has("ShadowPass", "ball_sky")) << "constant ambient gets the key light, which casts shadows";
    EXPECT_FALSE(fs::exists(options.out)) << "plan writes nothing";
    EXPECT_FALSE(r["gpu_device_created"]);
    std::string text = formatPlan(r);
    EXPECT_NE(text.find("cages/cage.usda: referenced by cube_a.usda"), std::string::npos) << text;
}

TEST_F(Fixture, EnvOverridesEveryScene) {
    writeHdr(root / "override.hdr", 1.0f);
    options.env = root / "override.hdr";
    options.plan = true;
    auto r = runTurntables(options).report;
    for (const auto& s : r["scenes"]) {
        EXPECT_EQ(s["environment"], "override.hdr");
        EXPECT_EQ(s["environment_origin"], "--env");
    }
    int bakes = 0;
    for (const auto& st : r["stages"]) bakes += st["stage"] == "LoadEnvironment";
    EXPECT_EQ(bakes, 1) << "one environment for four scenes: one bake";
}

TEST(Discovery, ReferencedLayersAreNotScenes) {
    fs::path d = test::scratchDir();
    write(d / "a.usda", "#usda 1.0\n(\n subLayers = [@./lights.usda@]\n)\ndef \"X\" (references = @sub/cage.usda@</C>) {}\n");
    write(d / "lights.usda", "#usda 1.0\n");
    write(d / "sub" / "cage.usda", "#usda 1.0\ndef Mesh \"C\" {}\n");
    write(d / "b.gltf", R"({"asset": {"version": "2.0"}, "buffers": [{"uri": "b.bin", "byteLength": 0}]})");
    write(d / "b.bin", "");
    write(d / "x" / "a.usda", "#usda 1.0\n");
    engine::FileIndex index("");
    Discovery found = discoverScenes(d, index);
    std::vector<std::string> stems;
    for (const auto& s : found.scenes) stems.push_back(s.stem);
    EXPECT_EQ(stems, (std::vector<std::string>{"a", "b", "x_a"})) << "two a.usda: qualified stems";
    ASSERT_EQ(found.others.size(), 2u);
    EXPECT_NE(found.others[0].reason.find("referenced by a.usda"), std::string::npos);
    ASSERT_EQ(found.scenes[0].layers.size(), 3u) << "a.usda, lights.usda, sub/cage.usda";
    EXPECT_EQ(found.scenes[1].layers.size(), 2u) << "b.gltf and its buffer";
}

}  // namespace
}  // namespace heliograph::turntable
