// Replays every input under tests/fuzz/regressions/<target>/ through the same entry points the
// libFuzzer targets use (tests/fuzz/fuzz_*.cpp), in the ordinary build: each file must be refused
// with InputError or accepted, never crash, hang or throw anything else. Crashes the fuzzers find
// land there as small files; an empty input and the honest seeds run too, so every target's
// harness is exercised even where a directory is still empty.
#include "tests/fuzz/fuzz_support.h"
#include "tests/robustness/bad_files.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

namespace heliograph::robustness {
namespace {

namespace fs = std::filesystem;

struct Target {
    std::string name;
    int (*run)(const std::uint8_t*, std::size_t);
};

void PrintTo(const Target& t, std::ostream* os) { *os << t.name; }

const fs::path kRegressions = HELIOGRAPH_FUZZ_REGRESSIONS_DIR;

void replay(const Target& t, const std::string& label, const std::string& bytes) {
    SCOPED_TRACE(t.name + ": " + label);
    EXPECT_NO_THROW(t.run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
}

class FuzzRegression : public ::testing::TestWithParam<Target> {};

TEST_P(FuzzRegression, EveryRegressionInputIsRefusedOrAccepted) {
    const Target& t = GetParam();
    replay(t, "empty input", "");
    replay(t, "garbage", garbage(1024, 31));
    std::vector<fs::path> files;
    if (fs::is_directory(kRegressions / t.name))
        for (const auto& e : fs::directory_iterator(kRegressions / t.name))
            if (e.is_regular_file() && e.path().filename().string()[0] != '.') files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) replay(t, f.filename().string(), readBytes(f));
    RecordProperty("inputs", static_cast<int>(files.size()));
}

INSTANTIATE_TEST_SUITE_P(Robustness, FuzzRegression,
                         ::testing::Values(Target{"usda", &fuzz::usda}, Target{"compose", &fuzz::compose}, Target{"usdz", &fuzz::usdz}, Target{"usdc", &fuzz::usdc},
                                           Target{"gltf", &fuzz::gltf}, Target{"latlong", &fuzz::latlong},
                                           Target{"ktx2", &fuzz::ktx2}, Target{"ktx2_roundtrip", &fuzz::ktx2RoundTrip},
                                           Target{"mtlx", &fuzz::mtlx}),
                         [](const auto& info) { return info.param.name; });

// The harnesses' own seeds (what run_fuzzers.sh starts from) go through cleanly too.
TEST(FuzzRegressionSeeds, HonestInputsPass) {
    replay({"usda", &fuzz::usda}, "mesh", usdaMesh("[(0,0,0), (1,0,0), (0,1,0)]", "[3]", "[0, 1, 2]"));
    replay({"usda", &fuzz::usda}, "reference", usda("def \"R\" (references = @other.usda@) {\n}\n"));
    replay({"compose", &fuzz::compose}, "layers",
           usda("def \"R\" (references = @a.usda@</A>) {\n}\n") + "\n@@@\n" +
               usda("def Xform \"A\" (payload = @b.usda@) {\n}\n") + "\n@@@\n" + usdaMesh("[(0,0,0), (1,0,0), (0,1,0)]", "[3]", "[0, 1, 2]"));
    replay({"ktx2_roundtrip", &fuzz::ktx2RoundTrip}, "cube", std::string("\x05\x01\x07\x02\x01", 5));
    replay({"usdz", &fuzz::usdz}, "package", usdzArchive({{"root.usda", usda("def Sphere \"S\" {\n}\n")}}));
    replay({"gltf", &fuzz::gltf}, "triangle", triangleGlb({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2}).bytes());
    replay({"latlong", &fuzz::latlong}, "hdr", hdrImage(16, 8));
    replay({"mtlx", &fuzz::mtlx}, "standard_surface",
           "<materialx version=\"1.39\"><image name=\"i\" type=\"color3\"><input name=\"file\" type=\"filename\" "
           "value=\"t.png\"/></image><standard_surface name=\"s\" type=\"surfaceshader\"><input "
           "name=\"base_color\" type=\"color3\" nodename=\"i\"/></standard_surface><surfacematerial name=\"m\" "
           "type=\"material\"><input name=\"surfaceshader\" type=\"surfaceshader\" nodename=\"s\"/>"
           "</surfacematerial></materialx>");
    // Two nodes feeding each other: the graph reader must stop, not recurse forever.
    replay({"mtlx", &fuzz::mtlx}, "cycle",
           "<materialx><multiply name=\"a\" type=\"float\"><input name=\"in1\" type=\"float\" nodename=\"b\"/>"
           "</multiply><multiply name=\"b\" type=\"float\"><input name=\"in1\" type=\"float\" nodename=\"a\"/>"
           "</multiply><gltf_pbr name=\"s\" type=\"surfaceshader\"><input name=\"metallic\" type=\"float\" "
           "nodename=\"a\"/></gltf_pbr><surfacematerial name=\"m\" type=\"material\"><input name=\"surfaceshader\" "
           "type=\"surfaceshader\" nodename=\"s\"/></surfacematerial></materialx>");
}

}  // namespace
}  // namespace heliograph::robustness
