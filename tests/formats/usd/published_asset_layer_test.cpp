// Issue 20 item 6 through the real binary: what `run` publishes for a glTF scene opens as USD.
// turntable.usda references asset.usda (the imported scene written as a USD layer, textures
// beside it), never the .gltf, which OpenUSD opens only through a glTF plugin; `inspect` and
// `render` open every published layer; every asset path they name resolves inside OUT/<stem>/;
// the composed stage keeps the source's metersPerUnit and upAxis and holds one DomeLight; and
// asset.usda renders as the glTF does (the USD importer reading our layer, against the glTF
// importer reading the source).
#include "formats/image/image_reader.h"
#include "tests/support/test_paths.h"
#include "tests/robustness/cli_runner.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;
using heliograph::robustness::describe;
using heliograph::robustness::RunResult;
using heliograph::robustness::runHeliograph;
using nlohmann::json;

namespace {
const fs::path kShowroom = fs::path(HELIOGRAPH_SOURCE_DIR) / "examples" / "showroom";

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

RunResult cli(const std::vector<std::string>& args) { return runHeliograph(args, std::chrono::seconds(300)); }

// Every @asset@ path a layer names, resolved against the layer, lies inside `dir` and exists.
void expectPathsInside(const fs::path& layer, const fs::path& dir) {
    const std::string text = slurp(layer);
    const std::regex asset("@([^@]+)@");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), asset); it != std::sregex_iterator(); ++it) {
        const fs::path p = fs::weakly_canonical(layer.parent_path() / (*it)[1].str());
        const std::string rel = p.lexically_relative(fs::weakly_canonical(dir)).generic_string();
        EXPECT_FALSE(rel.empty() || rel.starts_with("..")) << layer << " names " << (*it)[1] << ", outside " << dir;
        EXPECT_TRUE(fs::exists(p)) << layer << " names " << (*it)[1] << ", which is not there";
    }
}

// Largest and mean |a - b| over every pixel and RGB channel of two frames (0..1 values).
std::pair<double, double> difference(const fs::path& a, const fs::path& b) {
    const auto x = heliograph::image::readImage(a), y = heliograph::image::readImage(b);
    EXPECT_EQ(x.width, y.width);
    EXPECT_EQ(x.height, y.height);
    double worst = 0, sum = 0;
    long n = 0;
    for (int j = 0; j < std::min(x.height, y.height); ++j)
        for (int i = 0; i < std::min(x.width, y.width); ++i)
            for (int c = 0; c < 3; ++c) {
                const double d = std::abs(double(x.at(i, j, c)) - double(y.at(i, j, c)));
                worst = std::max(worst, d);
                sum += d, ++n;
            }
    return {worst, n ? sum / double(n) : 0.0};
}
}  // namespace

TEST(PublishedAssetLayer, GltfScenesPublishAUsdLayerThatOpensAndRendersAsTheGltf) {
    const fs::path root = heliograph::test::scratchDir();
    const fs::path dir = root / "assets", out = root / "out", cache = root / "cache";
    fs::create_directories(dir);
    std::vector<std::string> stems = {"beacon"};
    fs::copy(kShowroom / "beacon.gltf", dir / "beacon.gltf");
    // A shared model's embedded (glb) texture lands in textures/ beside asset.usda.
    if (auto shared = heliograph::test::sharedAssets()) {
        fs::copy(*shared / "gltf" / "BoxTextured" / "glTF-Binary" / "BoxTextured.glb", dir / "BoxTextured.glb");
        stems.push_back("BoxTextured");
    }
    const std::vector<std::string> small = {"--frames", "1", "--size", "48x48", "--cache", cache.string()};
    std::vector<std::string> args = {"run", dir.string(), "--out", out.string()};
    args.insert(args.end(), small.begin(), small.end());
    RunResult r = cli(args);
    ASSERT_EQ(r.status, 0) << describe(r);

    for (const auto& stem : stems) {
        SCOPED_TRACE(stem);
        const fs::path scene = out / stem;
        const std::string turntable = slurp(scene / "turntable.usda");
        EXPECT_NE(turntable.find("references = @./asset.usda@"), std::string::npos) << turntable;
        EXPECT_EQ(turntable.find(".gl"), std::string::npos) << "no USD tool without a glTF plugin opens it";
        for (const char* layer : {"turntable.usda", "asset.usda", "lighting.usda"}) {
            expectPathsInside(scene / layer, scene);
            RunResult i = cli({"inspect", (scene / layer).string(), "--json"});
            ASSERT_EQ(i.status, 0) << layer << ": " << describe(i);
        }
        RunResult i = cli({"inspect", (scene / "turntable.usda").string(), "--json"});
        const json j = json::parse(i.out);
        EXPECT_EQ(j["stage"]["metersPerUnit"], 1.0) << "glTF's metre";
        EXPECT_EQ(j["stage"]["upAxis"], "Y");
        int domes = 0;
        for (const auto& l : j["scene"]["lights"]) domes += l["type"] == "DomeLight";
        EXPECT_EQ(domes, 1) << j["scene"]["lights"].dump();
        if (stem == "BoxTextured") {
            EXPECT_FALSE(fs::is_empty(scene / "textures")) << "the glb's embedded image, as a file";
        }

        // render opens the published turntable, and asset.usda renders as its glTF source: for
        // the textured model where it is there (three renders cost ~10 s with the validation layers).
        if (stem != stems.back()) continue;
        auto render = [&](const fs::path& file, const std::string& name) {
            std::vector<std::string> a = {"render", file.string(), "-o", (root / name).string()};
            a.insert(a.end(), small.begin(), small.end());
            RunResult rr = cli(a);
            EXPECT_EQ(rr.status, 0) << file << ": " << describe(rr);
            return root / name / "frame.0001.png";
        };
        render(scene / "turntable.usda", stem + "_turntable");
        const std::string source = stem == "beacon" ? "beacon.gltf" : stem + ".glb";
        const auto [worst, mean] = difference(render(dir / source, stem + "_gltf"), render(scene / "asset.usda", stem + "_usd"));
        EXPECT_LE(worst, 2.0 / 255.0) << "asset.usda renders as " << source << " does (mean " << mean << ")";
    }
}
