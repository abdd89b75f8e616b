#include "tests/fuzz/fuzz_stage.h"

#include <memory>

#include "formats/usd/import.h"
#include "formats/usd/stage.h"

namespace heliograph::fuzz {

scene::Scene importMemoryStage(const std::string& rootLayer, usd::MemoryAssets assets) {
    usd::StageOptions options;
    options.assetRoots = {std::string(kMemoryRoot)};
    options.memoryAssets = std::make_shared<const usd::MemoryAssets>(std::move(assets));
    auto stage = usd::Stage::open(rootLayer, options);
    return usd::importStage(*stage);
}

}  // namespace heliograph::fuzz
