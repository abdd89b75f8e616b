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
                         ::testing::Values(Target{"usda", &fuzz::usda}, Target{"usdz", &fuzz::usdz}, Target{"usdc", &fuzz::usdc},
                                           Target{"gltf", &fuzz::gltf}, Target{"latlong", &fuzz::latlong},
                                           Target{"ktx2", &fuzz::ktx2}),
                         [](const auto& info) { return info.param.name; });

// The harnesses' own seeds (what run_fuzzers.sh starts from) go through cleanly too.
TEST(FuzzRegressionSeeds, HonestInputsPass) {
    replay({"usda", &fuzz::usda}, "mesh", usdaMesh("[(0,0,0), (1,0,0), (0,1,0)]", "[3]", "[0, 1, 2]"));
    replay({"usda", &fuzz::usda}, "reference", usda("def \"R\" (references = @other.usda@) {\n}\n"));
    replay({"usdz", &fuzz::usdz}, "package", usdzArchive({{"root.usda", usda("def Sphere \"S\" {\n}\n")}}));
    replay({"gltf", &fuzz::gltf}, "triangle", triangleGlb({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2}).bytes());
    replay({"latlong", &fuzz::latlong}, "hdr", hdrImage(16, 8));
}

}  // namespace
}  // namespace heliograph::robustness
