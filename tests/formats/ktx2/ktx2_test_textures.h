// Textures and raw field access shared by the KTX2 tests.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "formats/ktx2/texture.h"

namespace heliograph::ktx2::test {

// A valid texture whose every byte depends on (level, position, seed), so a level stored in the
// wrong place or order cannot compare equal.
Texture makeTexture(std::uint32_t vkFormat, std::uint32_t width, std::uint32_t height, std::uint32_t faces,
                    std::uint32_t levels, std::uint32_t seed = 1);

// Little-endian fields of an encoded file (the tests read bytes independently of the codec's
// own helpers).
std::uint32_t u32At(std::span<const std::uint8_t> bytes, std::size_t at);
std::uint64_t u64At(std::span<const std::uint8_t> bytes, std::size_t at);
void setU32(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint32_t v);
void setU64(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint64_t v);

// Level index entry `level`: byteOffset, byteLength, uncompressedByteLength.
struct LevelEntry {
    std::uint64_t offset, length, uncompressed;
};
LevelEntry levelEntry(std::span<const std::uint8_t> bytes, std::uint32_t level);

}  // namespace heliograph::ktx2::test
