#include "formats/image/orientation.h"

#include <algorithm>
#include <cstddef>

namespace heliograph::image {
namespace {

void swapPixels(FloatImage& image, int x0, int y0, int x1, int y1) {
    for (int c = 0; c < image.channels; ++c) std::swap(image.at(x0, y0, c), image.at(x1, y1, c));
}

void mirrorRows(FloatImage& image) {  // left <-> right
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width / 2; ++x) swapPixels(image, x, y, image.width - 1 - x, y);
}

void mirrorColumns(FloatImage& image) {  // top <-> bottom, a whole row at a time
    const std::size_t row = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.channels);
    for (int y = 0; y < image.height / 2; ++y)
        std::swap_ranges(image.pixels.begin() + static_cast<std::ptrdiff_t>(row * y),
                         image.pixels.begin() + static_cast<std::ptrdiff_t>(row * (y + 1)),
                         image.pixels.begin() + static_cast<std::ptrdiff_t>(row * (image.height - 1 - y)));
}

}  // namespace

bool isSupportedOrientation(int orientation) { return orientation >= 1 && orientation <= 4; }

void reorientToNormal(FloatImage& image, int orientation) {
    if (orientation == 2 || orientation == 3) mirrorRows(image);
    if (orientation == 3 || orientation == 4) mirrorColumns(image);
}

}  // namespace heliograph::image
