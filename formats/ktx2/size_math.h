// Overflow-safe size arithmetic shared by the KTX2 writer and reader. Header values come from
// untrusted files; computing sizes in 128 bits and refusing what does not fit 64 means a
// 2^31 x 2^31 header is a clean error rather than a wrapped, small, "valid" size.
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>

namespace heliograph::ktx2::detail {

// Mip `level` of a width x height image: each dimension halves, rounding down, never below 1.
inline std::uint32_t mipDimension(std::uint32_t size, std::uint32_t level) {
    return level >= 32 ? 1u : std::max(1u, size >> level);
}

// Tightly packed byte size of one level (all faces); nullopt when it exceeds 64 bits.
inline std::optional<std::uint64_t> levelByteSize128(std::uint32_t bytesPerTexel, std::uint32_t width,
                                                     std::uint32_t height, std::uint32_t faces,
                                                     std::uint32_t level) {
    unsigned __int128 size = static_cast<unsigned __int128>(mipDimension(width, level)) *
                             mipDimension(height, level) * bytesPerTexel * faces;
    if (size > UINT64_MAX) return std::nullopt;
    return static_cast<std::uint64_t>(size);
}

// a + b, or nullopt when it wraps.
inline std::optional<std::uint64_t> checkedAdd(std::uint64_t a, std::uint64_t b) {
    if (b > UINT64_MAX - a) return std::nullopt;
    return a + b;
}

// Rounds up to a multiple of `alignment` (> 0); the inputs here are file offsets well below 2^63.
inline std::uint64_t alignUp(std::uint64_t value, std::uint64_t alignment) {
    return (value + alignment - 1) / alignment * alignment;
}

}  // namespace heliograph::ktx2::detail
