// Fixed facts of the KTX 2.0 container (Khronos KTX File Format Specification 2.0): the file
// identifier, the sizes of the header and level index, and the level alignment rule.
#pragma once

#include <array>
#include <cstdint>
#include <numeric>

namespace heliograph::ktx2::detail {

// «KTX 20»\r\n\x1A\n: the guillemets catch 7-bit transfers, \r\n and \n catch line-ending
// conversion, \x1A stops DOS `type`.
inline constexpr std::array<std::uint8_t, 12> kIdentifier = {0xAB, 0x4B, 0x54, 0x58, 0x20, 0x32,
                                                             0x30, 0xBB, 0x0D, 0x0A, 0x1A, 0x0A};

inline constexpr std::uint64_t kHeaderBytes = 80;  // identifier + 9 u32 fields + index (4 u32, 2 u64)
inline constexpr std::uint64_t kLevelIndexEntryBytes = 24;  // byteOffset, byteLength, uncompressedByteLength

// Byte offsets of header fields.
inline constexpr std::size_t kVkFormatAt = 12;
inline constexpr std::size_t kTypeSizeAt = 16;
inline constexpr std::size_t kPixelWidthAt = 20;
inline constexpr std::size_t kPixelHeightAt = 24;
inline constexpr std::size_t kPixelDepthAt = 28;
inline constexpr std::size_t kLayerCountAt = 32;
inline constexpr std::size_t kFaceCountAt = 36;
inline constexpr std::size_t kLevelCountAt = 40;
inline constexpr std::size_t kSupercompressionAt = 44;
inline constexpr std::size_t kDfdOffsetAt = 48;
inline constexpr std::size_t kDfdLengthAt = 52;
inline constexpr std::size_t kKvdOffsetAt = 56;
inline constexpr std::size_t kKvdLengthAt = 60;
inline constexpr std::size_t kSgdOffsetAt = 64;
inline constexpr std::size_t kSgdLengthAt = 72;

// Every level starts at a multiple of lcm(texel block size, 4) when not supercompressed, so a
// level can be mapped and read as texels and as 32-bit words in place.
inline std::uint64_t levelAlignment(std::uint32_t bytesPerTexel) {
    return std::lcm<std::uint64_t, std::uint64_t>(bytesPerTexel, 4);
}

}  // namespace heliograph::ktx2::detail
