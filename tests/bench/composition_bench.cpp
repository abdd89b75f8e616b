// Composition benchmark (README "Performance", run by hand, never asserted): the largest cases
// of OpenUSD's Pcp museum, and a synthetic deep stack, a chain of N references (each layer
// references the next and adds a child) ending in 10 levels of nested variants, for N up to 1000.
// Prints the median and spread of Stage::open over the runs, and the size of what was composed.
//   composition_bench [runs=5] [museum dir]
#include "formats/usd/pcp_prim_index.h"
#include "formats/usd/stage.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <vector>

namespace fs = std::filesystem;
using namespace heliograph;

namespace {
struct Timing {
    double median, min, max;
};

template <class F>
Timing time(int runs, F&& f) {
    std::vector<double> ms;
    for (int i = 0; i < runs; ++i) {
        auto t0 = std::chrono::steady_clock::now();
        f();
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(ms.begin(), ms.end());
    return {ms[ms.size() / 2], ms.front(), ms.back()};
}

// layer_i.usda: /L (a child C_i, a property) references layer_{i+1}; the last holds 10 nested
// variant sets, each variant selecting the next set's variant.
fs::path writeDeepStack(const fs::path& dir, int n, int variantLevels) {
    fs::create_directories(dir);
    for (int i = 0; i < n; ++i) {
        std::ofstream out(dir / fmt::format("layer_{}.usda", i));
        out << "#usda 1.0\ndef \"L\" (\n    references = @layer_" << i + 1 << ".usda@</L>\n)\n{\n"
            << "    double d" << i << " = " << i << "\n    def \"C" << i << "\" {\n    }\n}\n";
    }
    std::ofstream out(dir / fmt::format("layer_{}.usda", n));
    out << "#usda 1.0\ndef \"L\" (\n    variants = { string v0 = \"a\" }\n    prepend variantSets = \"v0\"\n)\n{\n";
    std::string indent = "    ";
    for (int level = 0; level < variantLevels; ++level) {
        out << indent << "variantSet \"v" << level << "\" = {\n" << indent << "    \"a\" (\n";
        if (level + 1 < variantLevels)
            out << indent << "        variants = { string v" << level + 1 << " = \"a\" }\n"
                << indent << "        prepend variantSets = \"v" << level + 1 << "\"\n";
        out << indent << "    ) {\n" << indent << "        def \"V" << level << "\" {\n" << indent << "        }\n";
        indent += "        ";
    }
    for (int level = variantLevels - 1; level >= 0; --level) {
        indent.resize(indent.size() - 8);
        out << indent << "    }\n" << indent << "}\n";
    }
    out << "}\n";
    std::ofstream root(dir / "root.usda");
    root << "#usda 1.0\ndef \"World\" (\n    references = @layer_0.usda@</L>\n)\n{\n}\n";
    return dir / "root.usda";
}

std::size_t nodes(const usd::Stage& stage) {
    std::size_t n = 0;
    for (const auto& p : stage.prims()) n += p.index ? p.index->graph.nodes.size() : 0;
    return n;
}

void report(const std::string& name, const fs::path& root, int runs, usd::StageOptions options = {}) {
    std::unique_ptr<usd::Stage> stage;
    Timing t = time(runs, [&] { stage = usd::Stage::open(root.string(), options); });
    std::size_t specs = 0;
    for (const auto& p : stage->prims()) specs += p.opinions.size();
    fmt::print("{:<48} {:>9.2f} ms  [{:.2f} .. {:.2f}]  {:>6} prims {:>8} nodes {:>8} specs\n", name, t.median, t.min,
               t.max, stage->prims().size() - 1, nodes(*stage), specs);
}
}  // namespace

int main(int argc, char** argv) {
    const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
    const fs::path museum = argc > 2 ? fs::path(argv[2]) : fs::path(HELIOGRAPH_SHARED_DIR) / "assets/usd/openusd/pcp_museum";
    fmt::print("{} runs each; median [min .. max] of Stage::open\n", runs);
    for (const char* c : {"ErrorInvalidConflictingRelocates", "ImpliedAndAncestralInherits_ComplexEvaluation",
                          "TrickyInheritsAndRelocates5"}) {
        fs::path dir = museum / fmt::format("testPcpMuseum_{}.testenv", c) / c;
        if (!fs::exists(dir / "root.sdf")) continue;
        usd::StageOptions o;
        o.variantFallbacks = {{"standin", {"render"}}};
        report(fmt::format("museum {}", c), dir / "root.sdf", runs, o);
    }
    const fs::path scratch = fs::temp_directory_path() / "heliograph_composition_bench";
    for (int n : {125, 250, 500, 1000}) {
        fs::remove_all(scratch);
        report(fmt::format("deep stack: {} references, 10 variant levels", n), writeDeepStack(scratch, n, 10), runs);
    }
    fs::remove_all(scratch);
    return 0;
}
