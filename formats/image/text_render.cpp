#include "formats/image/text_render.h"

#include <stdexcept>

#include "formats/image/image_file.h"

namespace heliograph::image {

void renderText(FloatImage& rgba, int x, int y, const std::string& text, int size, const std::string& font,
                const float colour[4]) {
    if (rgba.channels != 4) throw std::invalid_argument("renderText needs an RGBA image");
    TextRequest r{.rgba = rgba.pixels.data(), .width = rgba.width, .height = rgba.height, .x = x, .y = y,
                  .text = text, .font = font, .size = size};
    for (int c = 0; c < 4; ++c) r.colour[c] = colour[c];
    rethrow(imageModule().renderText(r));
}

}  // namespace heliograph::image
