// Text drawn into an image (plot labels), by OpenImageIO's FreeType renderer in the image module.
#pragma once

#include <string>

#include "formats/image/float_image.h"

namespace heliograph::image {

// Draws `text` with its baseline starting at (x, y) into `rgba` (4 channels) in place, `size`
// pixels high, in `colour`, with the TrueType font file `font`. std::runtime_error when the
// font cannot be used.
void renderText(FloatImage& rgba, int x, int y, const std::string& text, int size, const std::string& font,
                const float colour[4]);

}  // namespace heliograph::image
