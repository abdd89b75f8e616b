#include "formats/image/load_limits.h"

#include <fmt/format.h>

#include "pipeline/core/error.h"

namespace heliograph::image {

void checkPixelLimit(const std::string& file, std::uint64_t width, std::uint64_t height,
                     std::uint64_t bytesPerPixel, const LoadLimits& limits) {
    // Header dimensions are at most 2^31 each, so the product fits in 64 bits; bytes may not,
    // hence MiB are computed in double.
    const std::uint64_t pixels = width * height;
    if (pixels <= limits.maxPixels) return;
    constexpr double kMiB = 1024.0 * 1024.0;
    throw InputError(
        file, fmt::format("image is {}x{}, which needs {:.0f} MiB, limit {:.0f} MiB", width, height,
                          static_cast<double>(pixels) * static_cast<double>(bytesPerPixel) / kMiB,
                          static_cast<double>(limits.maxPixels) * static_cast<double>(bytesPerPixel) / kMiB));
}

}  // namespace heliograph::image
