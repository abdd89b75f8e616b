// Writing KTX 2.0 files (Khronos KTX File Format Specification 2.0), uncompressed, no
// supercompression: header, level index, one Basic DFD, sorted key/value data, then the mip
// levels from the smallest to the largest, each aligned to lcm(texel size, 4).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "formats/ktx2/texture.h"

namespace heliograph::ktx2 {

// The complete file. Adds "KTXwriter" = "heliograph <version>" to the key/value data (replacing
// any given). Throws std::invalid_argument when `texture` is inconsistent: unsupported format,
// zero size, faceCount not 1 or 6, a non-square cube, a levelCount outside 1..maxLevelCount, a
// level whose byte size is wrong, a key that is empty, contains NUL, or is "KTXcubemapIncomplete"
// (Heliograph only writes complete cubes).
std::vector<std::uint8_t> encode(const Texture& texture);

// encode() written atomically (temporary name in the same directory, then rename).
void writeFile(const std::filesystem::path& path, const Texture& texture);

// The "KTXwriter" value this build writes.
const char* writerName();

}  // namespace heliograph::ktx2
