// Reading any image OpenImageIO understands as plain floats: used by tests and for EXR round
// trips, where the caller wants the file's channels exactly as stored.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "formats/image/float_image.h"
#include "formats/image/load_limits.h"

namespace heliograph::image {

// All channels of the first subimage as float, row 0 = top, nothing repaired. Throws InputError
// (naming the file) when it cannot be opened, is too large, or its pixels cannot all be read.
FloatImage readImage(const std::filesystem::path& path, const LoadLimits& limits = {});

// The same from an image held in memory (a glb buffer view, a USDZ member). name: for messages;
// its extension (or `extension`, e.g. ".png", when given) picks the decoder.
FloatImage readImageBytes(const std::vector<std::uint8_t>& bytes, const std::string& name,
                          const std::string& extension = {}, const LoadLimits& limits = {});

}  // namespace heliograph::image
