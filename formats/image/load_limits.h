// How large an image a loader accepts. Checked against the file's header before any pixel memory
// is allocated, so a corrupt or hostile header cannot make us ask for gigabytes.
#pragma once

#include <cstdint>
#include <string>

namespace heliograph::image {

struct LoadLimits {
    std::uint64_t maxPixels = 16384ull * 8192ull;  // a 16k lat-long: 2 GiB as RGBA float
};

// Throws InputError naming `file` when width*height exceeds the limit; `bytesPerPixel` is what
// the caller will allocate per pixel, used only to tell the user how much memory it would need.
void checkPixelLimit(const std::string& file, std::uint64_t width, std::uint64_t height,
                     std::uint64_t bytesPerPixel, const LoadLimits& limits);

}  // namespace heliograph::image
