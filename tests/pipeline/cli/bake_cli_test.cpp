// `heliograph bake` end to end, as a user runs it: products a KTX2 reader opens, the manifest,
// --json, and the bad-input contract (exit 2, one line naming the file, no partial output).
#include "formats/image/image_writers.h"
#include "formats/ktx2/ktx2_reader.h"
#include "tests/robustness/cli_runner.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace fs = std::filesystem;

namespace heliograph::test {
namespace {

using CliResult = robustness::RunResult;

// The robustness runner takes argv; these tests read better as one command line, so split it on
// spaces, keeping '...' together (no other shell syntax is used here).
CliResult runHeliograph(const std::string& line) {
    std::vector<std::string> args;
    std::string cur;
    bool quoted = false, any = false;
    for (char c : line) {
        if (c == '\'') {
            quoted = !quoted;
            any = true;
        } else if (c == ' ' && !quoted) {
            if (any) args.push_back(cur);
            cur.clear();
            any = false;
        } else {
            cur += c;
            any = true;
        }
    }
    if (any) args.push_back(cur);
    return robustness::runHeliograph(args);
}

// Small sizes keep each bake well under a second on lavapipe.
const std::string kSmall = " --cube-size 32 --irradiance-size 8 --lut-size 32 --lut-samples 8 ";

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

nlohmann::json readJson(const fs::path& p) {
    std::ifstream in(p);
    return nlohmann::json::parse(in);
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// A 2:1 lat-long EXR: a dim sky with a hot spot, optionally poisoned with NaN / Inf / negatives.
fs::path writeLatLong(const fs::path& path, int width, float sun, bool poison = false) {
    image::FloatImage img{width, width / 2, 3, {}};
    img.pixels.assign(std::size_t(width) * (width / 2) * 3, 0.5f);
    for (int c = 0; c < 3; ++c) img.at(width / 4, width / 8, c) = sun;
    if (poison) {
        img.at(1, 1, 0) = std::numeric_limits<float>::quiet_NaN();
        img.at(2, 1, 1) = std::numeric_limits<float>::infinity();
        img.at(3, 1, 2) = -4.0f;
    }
    image::writeExr(path, img);
    return path;
}

TEST(BakeCli, WritesFourProductsThatAKtx2ReaderOpensAndAManifest) {
    fs::path dir = scratchDir();
    fs::path src = writeLatLong(dir / "env.exr", 128, 20.0f);
    CliResult r = runHeliograph("bake " + q(src) + " -o " + q(dir / "out") + kSmall + "--cache " + q(dir / "cache") + " --exr");
    ASSERT_EQ(r.status, 0) << r.err;
    ktx2::Texture env = ktx2::readFile(dir / "out" / "environment.ktx2");
    EXPECT_EQ(env.faceCount, 6u);
    EXPECT_EQ(env.width, 32u);
    EXPECT_EQ(env.levelCount, 6u);  // the full chain 32 .. 1
    EXPECT_EQ(env.vkFormat, 97u);   // RGBA16F: nothing exceeds half range
    ktx2::Texture irr = ktx2::readFile(dir / "out" / "irradiance.ktx2");
    EXPECT_EQ(irr.width, 8u);
    EXPECT_EQ(irr.faceCount, 6u);
    ktx2::Texture pre = ktx2::readFile(dir / "out" / "prefiltered.ktx2");
    EXPECT_EQ(pre.levelCount, 5u);  // at least five levels, as the seed says
    ktx2::Texture lut = ktx2::readFile(dir / "out" / "brdf_lut.ktx2");
    EXPECT_EQ(lut.vkFormat, 83u);  // R16G16_SFLOAT
    EXPECT_EQ(lut.faceCount, 1u);
    nlohmann::json m = readJson(dir / "out" / "environment.json");
    EXPECT_EQ(m["source"]["content_hash"].get<std::string>().size(), 32u);
    EXPECT_EQ(m["roughness"], nlohmann::json::array({0.0, 0.25, 0.5, 0.75, 1.0}));
    EXPECT_EQ(m["products"]["prefiltered"]["mips"], 5);
    EXPECT_FALSE(m["device"]["name"].get<std::string>().empty());
    EXPECT_GT(m["timings"]["passes"].size(), 5u);
    EXPECT_TRUE(fs::exists(dir / "out" / "prefiltered_mip3.exr"));
    EXPECT_TRUE(fs::exists(dir / "out" / "environment_mip0.exr"));
}

TEST(BakeCli, JsonPrintsTheManifestAndTheLutComesFromTheCacheTheSecondTime) {
    fs::path dir = scratchDir();
    CliResult first = runHeliograph("bake --sky 'sun=35,120' -o " + q(dir / "a") + kSmall + "--cache " + q(dir / "c") + " --json");
    ASSERT_EQ(first.status, 0) << first.err;
    auto j1 = nlohmann::json::parse(first.out);
    EXPECT_EQ(j1["source"]["type"], "sky");
    EXPECT_FALSE(j1["brdf_lut_cache"]["hit"].get<bool>());
    CliResult second = runHeliograph("bake --sky 'sun=35,120' -o " + q(dir / "b") + kSmall + "--cache " + q(dir / "c") + " --json");
    ASSERT_EQ(second.status, 0) << second.err;
    EXPECT_TRUE(nlohmann::json::parse(second.out)["brdf_lut_cache"]["hit"].get<bool>());
    // Identical inputs give byte-identical products.
    for (const char* f : {"environment.ktx2", "irradiance.ktx2", "prefiltered.ktx2", "brdf_lut.ktx2"})
        EXPECT_EQ(slurp(dir / "a" / f), slurp(dir / "b" / f)) << f;
}

TEST(BakeCli, ASunBeyondHalfRangeIsStoredAsFloat32) {
    fs::path dir = scratchDir();
    fs::path src = writeLatLong(dir / "sun.exr", 128, 1e6f);  // one pixel; 5e4 per cube texel at 32^2
    CliResult r = runHeliograph("bake " + q(src) + " -o " + q(dir / "out") + kSmall + "--cache " + q(dir / "c"));
    ASSERT_EQ(r.status, 0) << r.err;
    nlohmann::json m = readJson(dir / "out" / "environment.json");
    EXPECT_EQ(m["products"]["environment"]["format"], "R32G32B32A32_SFLOAT");
    EXPECT_EQ(m["products"]["environment"]["non_finite"], 0);
    EXPECT_GT(m["products"]["environment"]["max_value"].get<double>(), 65504.0);
}

TEST(BakeCli, BadPixelsAreReplacedCountedAndWarned) {
    fs::path dir = scratchDir();
    fs::path src = writeLatLong(dir / "bad.exr", 128, 2.0f, true);
    CliResult r = runHeliograph("bake " + q(src) + " -o " + q(dir / "out") + kSmall + "--cache " + q(dir / "c"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("replaced 3 bad pixel values"), std::string::npos) << r.err;
    nlohmann::json m = readJson(dir / "out" / "environment.json");
    EXPECT_EQ(m["source"]["repairs"]["nan"], 1);
    EXPECT_EQ(m["source"]["repairs"]["pos_inf"], 1);
    EXPECT_EQ(m["source"]["repairs"]["negative"], 1);
    for (const char* p : {"environment", "irradiance", "prefiltered"}) EXPECT_EQ(m["products"][p]["non_finite"], 0);
}

void expectBadInput(const CliResult& r, const std::string& mentions) {
    EXPECT_EQ(r.status, 2) << r.err;
    ASSERT_EQ(r.errLines().size(), 1u) << r.err;
    EXPECT_NE(r.err.find(mentions), std::string::npos) << r.err;
}

TEST(BakeCli, BadInputIsOneLineExitTwoAndLeavesEarlierOutputIntact) {
    fs::path dir = scratchDir();
    fs::path good = writeLatLong(dir / "good.exr", 128, 3.0f);
    ASSERT_EQ(runHeliograph("bake " + q(good) + " -o " + q(dir / "out") + kSmall + "--cache " + q(dir / "c")).status, 0);
    std::string before = slurp(dir / "out" / "environment.ktx2");

    expectBadInput(runHeliograph("bake " + q(dir / "missing.hdr") + " -o " + q(dir / "out")), "missing.hdr");
    image::FloatImage square{64, 64, 3, std::vector<float>(64 * 64 * 3, 1.0f)};
    image::writeExr(dir / "square.exr", square);
    expectBadInput(runHeliograph("bake " + q(dir / "square.exr") + " -o " + q(dir / "out")), "square.exr");
    {
        std::ofstream(dir / "garbage.hdr") << "#?RADIANCE\nthis is not an image";
    }
    expectBadInput(runHeliograph("bake " + q(dir / "garbage.hdr") + " -o " + q(dir / "out")), "garbage.hdr");
    expectBadInput(runHeliograph("bake --sky 'sun=35,120 cloudy=1' -o " + q(dir / "out")), "cloudy");
    expectBadInput(runHeliograph("bake " + q(good) + " --cube-size 100 -o " + q(dir / "out")), "power of two");
    expectBadInput(runHeliograph("bake -o " + q(dir / "out")), "exactly one");

    EXPECT_EQ(slurp(dir / "out" / "environment.ktx2"), before);
    for (const auto& e : fs::directory_iterator(dir))  // no staging directories left behind
        EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(DoctorCli, NamesTheDeviceAndTheDescriptorSetLimit) {
    CliResult r = runHeliograph("doctor --json");
    ASSERT_EQ(r.status, 0) << r.err;
    auto j = nlohmann::json::parse(r.out);
    EXPECT_GE(j["limits"]["maxBoundDescriptorSets"].get<int>(), 4);
    EXPECT_FALSE(j["chosen"]["name"].get<std::string>().empty());
    EXPECT_TRUE(j["formats"].contains("R16G16_SFLOAT"));
    EXPECT_EQ(runHeliograph("doctor --device no-such-gpu").status, 2) << "a --device that matches nothing is bad input";
}

}  // namespace
}  // namespace heliograph::test
