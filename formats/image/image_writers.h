// Writing images atomically: the file is encoded in memory and then handed to writeFileAtomic
// (temporary name in the same directory, fsync, rename), so a crash or a full disk never leaves
// a half-written EXR or PNG where a reader, or the cache, would take it for a finished one.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "formats/image/float_image.h"

namespace heliograph::image {

// path:  destination; written as OpenEXR whatever its extension says.
// image: 1 to 4 channels (Y / RG / RGB / RGBA), stored as 32-bit FLOAT with ZIP compression, so
//        values past half-float range (suns of 1e5 and more) survive exactly.
void writeExr(const std::filesystem::path& path, const FloatImage& image);

// The same EXR in memory, as HALF (16-bit float) when `half`: embedded textures converted into
// the rendering space (formats/colour) keep 11 bits of mantissa at a quarter of FLOAT's size.
std::vector<std::uint8_t> encodeExr(const FloatImage& image, bool half);

// path:     destination; written as PNG whatever its extension says.
// rgba8:    width * height * channels bytes, row 0 = top.
// channels: 1 (grey), 2 (grey + alpha), 3 (RGB) or 4 (RGBA).
void writePng(const std::filesystem::path& path, const std::vector<std::uint8_t>& rgba8, int width,
              int height, int channels);
// The same PNG in memory.
std::vector<std::uint8_t> encodePng(const std::vector<std::uint8_t>& rgba8, int width, int height, int channels);

}  // namespace heliograph::image
