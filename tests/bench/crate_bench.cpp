// crate_bench CRATE [TEXT] [REPS]: the crate (usdc) reader beside the usda parser on one scene.
// CRATE is a .usdc/.usd crate layer or a .usdz whose root is one; TEXT the same scene as usda (by
// default the crate layer written out as usda). Interleaved runs of:
//   read:    readCrate, then every value decoded (lazy arrays included)  vs  parseUsda of the text;
//   inspect: Stage::open + describeStage (compose, import, describe) of each file.
// Prints median (min-max) milliseconds and throughput in MB/s of decompressed array data (array
// elements times their in-file scalar size: float 4, half 2, double 8, int 4, ...), for the whole
// read and for the array decoding alone.
#include "formats/usd/crate.h"
#include "formats/usd/inspect.h"
#include "formats/usd/parser.h"
#include "formats/usd/stage.h"
#include "pipeline/core/error.h"
#include "tests/formats/usd/layer_compare.h"
#include "tests/formats/usd/usda_writer.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>

using namespace heliograph;
using namespace heliograph::usd;
namespace fs = std::filesystem;

namespace {

double scalarBytes(const std::string& typeName) {
    const std::string t = typeName.substr(0, typeName.find('['));
    if (t.find("half") != std::string::npos || t.back() == 'h') return 2;
    if (t.find("double") != std::string::npos || t.back() == 'd' || t == "timecode") return 8;
    if (t == "int64" || t == "uint64") return 8;
    if (t == "uchar" || t == "bool") return 1;
    return 4;  // float, int, uint and their tuples (point3f, texCoord2f, ...)
}

// Bytes of numeric array data in `layer`: defaults and time samples of array-valued attributes.
double arrayBytes(const Layer& layer) {
    double total = 0;
    auto add = [&](const Value& v, const std::string& type) {
        if (auto* a = v.numbers(); a && !a->tuple) total += a->data.size() * scalarBytes(type);
    };
    for (const auto& [path, spec] : layer.specs) {
        if (spec.specType != SpecType::Attribute || spec.typeName.find("[]") == std::string::npos) continue;
        if (const Value* d = spec.field("default")) add(*d, spec.typeName);
        if (const Value* ts = spec.field("timeSamples"); ts && ts->timeSamples())
            for (const auto& s : ts->timeSamples()->samples) add(s.value, spec.typeName);
    }
    return total;
}

struct Timing {
    std::vector<double> ms;
    void add(double v) { ms.push_back(v); }
    std::string str() {
        std::sort(ms.begin(), ms.end());
        return fmt::format("{:.3f} ms ({:.3f}-{:.3f})", ms[ms.size() / 2], ms.front(), ms.back());
    }
    double median() {
        std::sort(ms.begin(), ms.end());
        return ms[ms.size() / 2];
    }
};

double time(const std::function<void()>& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::cerr << "usage: crate_bench CRATE [TEXT] [REPS]\n";
        return 2;
    }
    try {
        const std::string cratePath = argv[1];
        const int reps = argc > 3 ? std::stoi(argv[3]) : 21;
        AssetResolver resolver;
        std::string id = cratePath;
        if (fs::path(id).extension() == ".usdz") id += "[" + resolver.package(id)->members().front().name + "]";
        const SharedBytes crateBytes = *resolver.bytes(id);
        auto crateLayer = readCrate(crateBytes, id);
        test::resolveAllValues(*crateLayer);
        std::string textPath = argc > 2 ? argv[2] : "";
        if (textPath.empty()) {
            textPath = (fs::temp_directory_path() / (fs::path(cratePath).stem().string() + ".crate_bench.usda")).string();
            std::ofstream(textPath) << test::writeUsda(*crateLayer).text;
        }
        std::ifstream in(textPath);
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const double bytes = arrayBytes(*crateLayer);
        fmt::print("crate {} ({} bytes), text {} ({} bytes), {:.0f} bytes of array data, {} runs each\n", cratePath,
                   crateBytes.data.size(), textPath, text.size(), bytes, reps);
        Timing readCrateT, openCrateT, arraysT, parseTextT, inspectCrateT, inspectTextT;
        for (int i = 0; i < reps; ++i) {
            std::shared_ptr<Layer> opened;
            openCrateT.add(time([&] { opened = readCrate(crateBytes, id); }));
            arraysT.add(time([&] { test::resolveAllValues(*opened); }));
            readCrateT.add(time([&] { test::resolveAllValues(*readCrate(crateBytes, id)); }));
            parseTextT.add(time([&] { test::resolveAllValues(*parseUsda(text, textPath)); }));
            inspectCrateT.add(time([&] { describeStage(*Stage::open(cratePath)); }));
            inspectTextT.add(time([&] { describeStage(*Stage::open(textPath)); }));
        }
        const double crateMs = readCrateT.median(), textMs = parseTextT.median();
        fmt::print("read   crate {}  {:.1f} MB/s of array data\n", readCrateT.str(), bytes / 1e6 / (crateMs / 1e3));
        fmt::print("  open (structure and eager values) {}\n", openCrateT.str());
        const double arraysMs = arraysT.median();
        fmt::print("  arrays decoded on first use      {}  {:.1f} MB/s\n", arraysT.str(), bytes / 1e6 / (arraysMs / 1e3));
        fmt::print("parse  text  {}  {:.1f} MB/s of array data\n", parseTextT.str(), bytes / 1e6 / (textMs / 1e3));
        fmt::print("inspect crate {}\ninspect text  {}\n", inspectCrateT.str(), inspectTextT.str());
    } catch (const InputError& e) {
        std::cerr << "crate_bench: " << e.what() << "\n";
        return 2;
    }
    return 0;
}
