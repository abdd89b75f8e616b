// Agreement with Storm, OpenUSD's own renderer, on OpenUSD's imaging test scenes: each scene is
// rendered by the real binary with the harness's settings (storm_harness.h), at the baseline's
// 640x480, and compared with Storm's baseline image in the harness's own encoding (linear values
// written to 8 bits, image_compare.h). Each case's tolerance (worst channel's mean and 95th
// percentile of |ours - Storm|) is its measured agreement plus a margin; README lists them and
// what the remaining differences are. Each materialX* scene must agree with our render of its
// native* twin more closely than either agrees with Storm: the MaterialX document is read into
// the same material. With HELIOGRAPH_STORM_SHEETS=DIR, contact sheets (ours | Storm | 4x|diff|)
// and agreement.txt are written there; HELIOGRAPH_STORM_EXTRA_ARGS adds render arguments (to
// measure what an option changes: the tolerances hold for the defaults only).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "formats/image/image_reader.h"
#include "tests/robustness/cli_runner.h"
#include "tests/storm/image_compare.h"
#include "tests/storm/storm_harness.h"
#include "tests/support/test_paths.h"

using namespace heliograph;
using namespace heliograph::storm;
namespace fs = std::filesystem;

namespace {
struct Rendered {
    image::FloatImage ours;  // quantized as Storm's harness writes
    Agreement withStorm;
};

// One render per case per test run (the twins' comparison reuses them).
std::map<std::string, Rendered>& cache() {
    static std::map<std::string, Rendered> c;
    return c;
}

const Rendered* render(const StormCase& c, const fs::path& openusd) {
    auto it = cache().find(c.name);
    if (it != cache().end()) return &it->second;
    const fs::path scratch = test::scratchDir() / c.name;
    const fs::path out = scratch / ("render_" + c.name);
    auto args = renderArguments(c, openusd, out, scratch);
    // For measuring what a renderer option changes (README): extra arguments, space-separated.
    if (const char* extra = std::getenv("HELIOGRAPH_STORM_EXTRA_ARGS")) {
        std::istringstream words(extra);
        for (std::string w; words >> w;) args.push_back(w);
    }
    robustness::RunResult r = robustness::runHeliograph(args, std::chrono::seconds(600));
    if (r.status != 0) {
        ADD_FAILURE() << c.name << ": render failed: " << robustness::describe(r);
        return nullptr;
    }
    Rendered result;
    result.ours = quantizeLinear(image::readImage(out / "frame.0001.exr"));
    fs::remove_all(out);
    if (c.baseline.empty()) return &cache().emplace(c.name, std::move(result)).first->second;
    const image::FloatImage storm = image::readImage(openusd / c.dir / "baseline" / c.baseline);
    result.withStorm = compare(result.ours, storm);
    if (const char* sheets = std::getenv("HELIOGRAPH_STORM_SHEETS")) {
        writeContactSheet(fs::path(sheets) / (c.name + ".png"), result.ours, storm);
        std::ofstream(fs::path(sheets) / "agreement.txt", std::ios::app)
            << c.name << " vs Storm " << c.baseline << ": " << result.withStorm.describe() << "\n";
    }
    return &cache().emplace(c.name, std::move(result)).first->second;
}

const StormCase* findCase(const std::string& name) {
    for (const StormCase& c : stormCases())
        if (c.name == name) return &c;
    return nullptr;
}

class StormAgreement : public ::testing::TestWithParam<StormCase> {};
}  // namespace

TEST_P(StormAgreement, WithinTolerance) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    const StormCase& c = GetParam();
    const fs::path openusd = assets / "usd" / "openusd";
    if (c.baseline.empty()) GTEST_SKIP() << c.name << " is a twin only (no baseline of its own)";
    if (!fs::exists(openusd / c.dir / c.scene) || !fs::exists(openusd / c.dir / "baseline" / c.baseline))
        GTEST_SKIP() << c.dir << "/" << c.scene << " or its baseline is not in shared/";
    const Rendered* r = render(c, openusd);
    ASSERT_TRUE(r);
    RecordProperty("agreement", r->withStorm.describe());
    EXPECT_LE(r->withStorm.worstMean(), c.meanTolerance) << c.name << ": " << r->withStorm.describe();
    EXPECT_LE(r->withStorm.worstP95(), c.p95Tolerance) << c.name << ": " << r->withStorm.describe();
    if (c.twin.empty()) return;
    const StormCase* twin = findCase(c.twin);
    ASSERT_TRUE(twin);
    const Rendered* native = render(*twin, openusd);
    ASSERT_TRUE(native);
    const Agreement twins = compare(r->ours, native->ours);
    if (const char* sheets = std::getenv("HELIOGRAPH_STORM_SHEETS"))
        std::ofstream(fs::path(sheets) / "agreement.txt", std::ios::app)
            << c.name << " vs our " << c.twin << ": " << twins.describe() << "\n";
    // The twins render the same material: closer to each other than either is to Storm, in mean
    // and in p95 (a twin without a baseline of its own is held to the MaterialX scene's).
    const Agreement& nativeStorm = twin->baseline.empty() ? r->withStorm : native->withStorm;
    EXPECT_LT(twins.worstMean(), std::min(r->withStorm.worstMean(), nativeStorm.worstMean()))
        << c.name << " vs " << c.twin << ": " << twins.describe();
    EXPECT_LE(twins.worstP95(), std::min(r->withStorm.worstP95(), nativeStorm.worstP95()))
        << c.name << " vs " << c.twin << ": " << twins.describe();
}

INSTANTIATE_TEST_SUITE_P(Openusd, StormAgreement, ::testing::ValuesIn(stormCases()),
                         [](const ::testing::TestParamInfo<StormCase>& info) { return info.param.name; });
