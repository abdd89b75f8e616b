// Every shared case of OpenUSD's Pcp composition museum composes as Pcp recorded it: the same
// prims in the same order, and for each its prim stack (layer + spec path, strongest first),
// child names, prohibited child names, property names and variant selections; and, but for the
// cases listed below, each property's stack, relationship targets and attribute connections. Options follow
// each case's registration in OpenUSD's pxr/usd/pcp/CMakeLists.txt (testPcpCompositionResults
// arguments and environment); the baselines come from Pcp's non-USD mode.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <regex>

#include "formats/usd/stage.h"
#include "pipeline/core/error.h"
#include "tests/formats/usd/pcp_museum.h"
#include "tests/support/test_paths.h"

using namespace heliograph;
namespace fs = std::filesystem;

namespace {
struct MuseumCase {
    std::string name;      // testPcpMuseum_<name>.testenv
    std::string baseline;  // compositionResults_<baseline>.txt
};
void PrintTo(const MuseumCase& c, std::ostream* os) { *os << c.name; }

// Cases whose property results (property stacks, relationship targets, attribute connections)
// differ from Pcp's record, and why; their prims must still agree in full. Each must still
// differ, so a fix shows up here. Pcp validates target paths in Pcp_TargetIndexBuilder
// (pxr/usd/pcp/targetIndex.cpp); we translate targets through the map functions only.
const std::map<std::string, std::string>& knownPropertyDifferences() {
    static const std::map<std::string, std::string> m = {
        {"BasicRelocateToAnimInterfaceAsNewRootPrim",
         "a target authored in the referenced layer at a path that layer relocates (Path/Anim) is "
         "dropped by Pcp as a target into a relocation source; we map it to the relocated prim"},
        {"RelocateToNone",
         "a target at a prim relocated to nowhere is dropped by Pcp; our map function still maps it"},
    };
    return m;
}

std::vector<MuseumCase> museumCases() {
    std::vector<MuseumCase> cases;
    auto assets = test::sharedAssets();
    if (!assets) return cases;
    fs::path dir = *assets / "usd" / "openusd" / "pcp_museum";
    if (!fs::is_directory(dir)) return cases;
    for (auto& e : fs::directory_iterator(dir)) {
        std::string n = e.path().filename().string();
        const std::string prefix = "testPcpMuseum_", suffix = ".testenv";
        if (n.rfind(prefix, 0) != 0 || n.size() <= prefix.size() + suffix.size()) continue;
        std::string name = n.substr(prefix.size(), n.size() - prefix.size() - suffix.size());
        // TimeCodesPerSecond is registered several times; its first registration composes root.sdf.
        cases.push_back({name, name == "TimeCodesPerSecond" ? "TimeCodesPerSecond1" : name});
    }
    std::sort(cases.begin(), cases.end(), [](auto& a, auto& b) { return a.name < b.name; });
    return cases;
}

// The options testPcpCompositionResults ran each case with.
usd::StageOptions optionsFor(const std::string& name, const test::MuseumResults& baseline, const fs::path& testenv) {
    usd::StageOptions o;
    o.variantFallbacks = {{"standin", {"render"}}};  // the script's default
    o.instancing = false;                            // Pcp instances only in USD mode...
    if (name == "BasicInstancingAndNestedInstances" || name == "BasicPayloadDiamond")
        o.instancing = true;  // ...unless PCP_OVERRIDE_INSTANCEABLE=1
    if (name == "BasicPayloadDiamond") {
        o.loadPayload = [](const usd::SdfPath& p) { return !std::regex_search(p.str(), std::regex("^/RootUnloaded")); };
    }
    if (!baseline.sessionLayer.empty()) o.sessionLayer = (testenv / baseline.sessionLayer).string();
    o.assetRoots = {testenv.string()};
    o.keepPrimsWithoutSpecs = true;
    return o;
}
}  // namespace

class PcpMuseum : public ::testing::TestWithParam<MuseumCase> {};

TEST_P(PcpMuseum, ComposesAsPcpRecorded) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    const MuseumCase& c = GetParam();
    fs::path testenv = assets / "usd" / "openusd" / "pcp_museum" / ("testPcpMuseum_" + c.name + ".testenv");
    fs::path baselineFile = testenv / "baseline" / ("compositionResults_" + c.baseline + ".txt");
    ASSERT_TRUE(fs::exists(baselineFile)) << baselineFile;
    test::MuseumResults expected = test::readMuseumBaseline(baselineFile);
    ASSERT_FALSE(expected.rootLayer.empty());
    std::unique_ptr<usd::Stage> stage;
    try {
        stage = usd::Stage::open((testenv / expected.rootLayer).string(), optionsFor(c.name, expected, testenv));
    } catch (const InputError& e) {
        FAIL() << "composing " << c.name << " stopped: " << e.what();
    }
    test::MuseumResults actual = test::describeForMuseum(*stage);
    if (const char* dump = std::getenv("HELIOGRAPH_MUSEUM_DUMP")) {
        std::ofstream(fs::path(dump) / (c.baseline + ".txt")) << test::formatMuseumResults(actual);
    }
    EXPECT_EQ(test::firstDifference(expected, actual, false), "") << c.name << "'s prims differ from Pcp's record";
    std::string diff = test::firstDifference(expected, actual, true);
    auto known = knownPropertyDifferences().find(c.name);
    if (known == knownPropertyDifferences().end()) {
        EXPECT_EQ(diff, "") << c.name << "'s properties differ from Pcp's record";
    } else {
        EXPECT_NE(diff, "") << c.name << " now composes as Pcp did; remove it from knownPropertyDifferences ("
                            << known->second << ")";
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, PcpMuseum, ::testing::ValuesIn(museumCases()),
                         [](const ::testing::TestParamInfo<MuseumCase>& info) { return info.param.name; });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(PcpMuseum);
