// Composition across several fuzzed layers: the input is up to four USDA layers separated by
// lines of "@@@" (root.usda, a.usda, b.usda, c.usda, all in memory), so references, payloads,
// variants, inherits, specializes and sublayers between them are all mutated at once, cycles
// included. What composes is then queried the way import does (every prim found again by its
// path, every property's value, targets and connections) and imported.
#include "formats/usd/import.h"
#include "formats/usd/stage.h"
#include "pipeline/core/error.h"
#include "tests/fuzz/fuzz_stage.h"
#include "tests/fuzz/fuzz_support.h"

#include <memory>

namespace heliograph::fuzz {

namespace {

constexpr std::string_view kSeparator = "\n@@@\n";
constexpr const char* kLayerNames[] = {"root.usda", "a.usda", "b.usda", "c.usda"};

usd::MemoryAssets splitLayers(std::string_view text) {
    usd::MemoryAssets layers;
    for (const char* name : kLayerNames) {
        const std::size_t end = text.find(kSeparator);
        layers[memoryPath(name)] = std::string(text.substr(0, end));
        if (end == std::string_view::npos) break;
        text.remove_prefix(end + kSeparator.size());
    }
    return layers;
}

void queryEveryPrim(const usd::Stage& stage) {
    for (const usd::Prim& prim : stage.prims()) {
        if (stage.find(prim.path) != &prim) __builtin_trap();  // the index holds every prim
        for (const std::string& name : prim.propertyNames) {
            std::string type;
            (void)stage.attribute(prim, name, &type);
            (void)stage.relationshipTargets(prim, name);
            (void)stage.connections(prim, name);
        }
    }
}

}  // namespace

int compose(const std::uint8_t* data, std::size_t size) {
    usd::StageOptions options;
    options.assetRoots = {std::string(kMemoryRoot)};
    options.memoryAssets = std::make_shared<const usd::MemoryAssets>(splitLayers(asText(data, size)));
    try {
        auto stage = usd::Stage::open(memoryPath("root.usda"), options);
        queryEveryPrim(*stage);
        refineSmallMeshes(usd::importStage(*stage));
    } catch (const InputError&) {
    }
    return 0;
}

}  // namespace heliograph::fuzz

HELIOGRAPH_FUZZ_ENTRY(compose)
