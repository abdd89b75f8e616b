// A texture as Heliograph stores it in KTX2: 2D or cube, one array layer, uncompressed,
// with a mip chain. Plain data; the codec lives in ktx2_writer.h / ktx2_reader.h.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace heliograph::ktx2 {

struct Texture {
    std::uint32_t vkFormat = 0;  // one of ktx2::format (vk_format.h)
    std::uint32_t width = 0;     // of level 0, in texels
    std::uint32_t height = 0;
    std::uint32_t faceCount = 1;   // 1 (2D) or 6 (cube: width == height)
    std::uint32_t levelCount = 1;  // 1 .. maxLevelCount(width, height)
    // levels[i]: every face of mip i, tightly packed, faces in Vulkan order +X -X +Y -Y +Z -Z,
    // each face's rows top to bottom; exactly levelByteSize(vkFormat, width, height, faceCount, i) bytes.
    std::vector<std::vector<std::uint8_t>> levels;
    // Metadata. KTX2 values are bytes; here they are strings, written with a terminating NUL
    // (as the spec asks for text values) and read back without it.
    std::map<std::string, std::string> keyValues;
};

}  // namespace heliograph::ktx2
