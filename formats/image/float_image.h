// A plain float image in memory: interleaved channels, row-major, row 0 is the TOP row (the
// order OpenImageIO and every image file we read use, so no flip is ever needed on load).
#pragma once

#include <cstddef>
#include <vector>

namespace heliograph::image {

struct FloatImage {
    int width = 0;
    int height = 0;
    int channels = 0;
    std::vector<float> pixels;  // width * height * channels floats

    float& at(int x, int y, int c) { return pixels[index(x, y, c)]; }
    float at(int x, int y, int c) const { return pixels[index(x, y, c)]; }

    // size_t arithmetic: a 16384x8192 RGBA image has 2^29 floats, near the limit of int.
    std::size_t index(int x, int y, int c) const {
        return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) *
                   static_cast<std::size_t>(channels) +
               static_cast<std::size_t>(c);
    }
};

}  // namespace heliograph::image
