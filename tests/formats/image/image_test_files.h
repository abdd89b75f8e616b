// Small files the image tests make for themselves: Radiance .hdr written by OpenImageIO or by
// hand, raw bytes, truncated copies.
#pragma once

#include "tests/support/test_bytes.h"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "formats/image/float_image.h"

namespace heliograph::image::test {

// A FloatImage of the given shape whose every value is f(x, y, c).
template <class F>
FloatImage makeImage(int width, int height, int channels, F f) {
    FloatImage image;
    image.width = width;
    image.height = height;
    image.channels = channels;
    image.pixels.resize(static_cast<std::size_t>(width) * height * channels);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < channels; ++c) image.at(x, y, c) = f(x, y, c);
    return image;
}

// Writes an RGB image as Radiance .hdr through OpenImageIO (RLE for widths 8..32767).
void writeHdr(const std::filesystem::path& path, const FloatImage& rgb);

using heliograph::test::readBytes;
using heliograph::test::writeBytes;

// Keeps the first `fraction` of the file's bytes.
void truncateFile(const std::filesystem::path& path, double fraction);

using heliograph::test::garbageBytes;

}  // namespace heliograph::image::test
