// Reading any image OpenImageIO understands as plain floats: used by tests and for EXR round
// trips, where the caller wants the file's channels exactly as stored.
#pragma once

#include <filesystem>

#include "formats/image/float_image.h"
#include "formats/image/load_limits.h"

namespace heliograph::image {

// All channels of the first subimage as float, row 0 = top, nothing repaired. Throws InputError
// (naming the file) when it cannot be opened, is too large, or its pixels cannot all be read.
FloatImage readImage(const std::filesystem::path& path, const LoadLimits& limits = {});

}  // namespace heliograph::image
