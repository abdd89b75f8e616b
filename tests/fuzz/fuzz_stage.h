// What the USD fuzz targets share: a layer written to the scratch directory opened as a stage
// whose asset root is that directory, then imported as inspect and render import it.
#pragma once

#include <filesystem>

#include "formats/scene.h"

namespace heliograph::fuzz {

// Opens `root` (a file under scratch()) as a stage rooted at scratch() and imports it. Throws
// InputError for bad input, like every reader it calls.
scene::Scene importScratchStage(const std::filesystem::path& root);

}  // namespace heliograph::fuzz
