// What the USD fuzz targets share: a stage whose every layer is in memory (usd::MemoryAssets
// under kMemoryRoot, which is also its asset root: no input reaches a file of the machine, and
// no input costs a file write), composed and imported as inspect and render import it.
#pragma once

#include <string>
#include <string_view>

#include "formats/scene.h"
#include "formats/usd/asset_resolver.h"

namespace heliograph::fuzz {

// The directory the in-memory stages live in; nothing is there on disk.
inline constexpr std::string_view kMemoryRoot = "/heliograph-fuzz";

// kMemoryRoot/name.
inline std::string memoryPath(std::string_view name) { return std::string(kMemoryRoot) + "/" + std::string(name); }

// Opens `rootLayer` (a key of `assets`) as a stage that reads only `assets`, and imports it.
// Throws InputError for bad input, like every reader it calls.
scene::Scene importMemoryStage(const std::string& rootLayer, usd::MemoryAssets assets);

}  // namespace heliograph::fuzz
