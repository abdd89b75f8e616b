#include "tests/fuzz/fuzz_stage.h"

#include "formats/usd/import.h"
#include "formats/usd/stage.h"
#include "tests/fuzz/fuzz_support.h"

namespace heliograph::fuzz {

scene::Scene importScratchStage(const std::filesystem::path& root) {
    usd::StageOptions options;
    options.assetRoots = {scratch().string()};
    auto stage = usd::Stage::open(root.string(), options);
    return usd::importStage(*stage);
}

}  // namespace heliograph::fuzz
