// Converting float texels to and from the little-endian bytes a KTX2 level holds.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace heliograph::ktx2 {

// Floats to IEEE binary16 (for the *16_SFLOAT formats), rounding to nearest even. Values beyond
// half range (|v| > 65504, e.g. a 1e5 sun) become +-Inf and NaN stays NaN: the caller decides
// beforehand whether to clamp or to store 32-bit floats instead.
std::vector<std::uint8_t> packHalf(std::span<const float> values);

// binary16 bytes back to floats (exact); throws std::invalid_argument for an odd byte count.
std::vector<float> unpackHalf(std::span<const std::uint8_t> bytes);

// Floats to / from their 32-bit little-endian bytes (for the *32_SFLOAT formats); unpackFloat
// throws std::invalid_argument unless the byte count is a multiple of 4.
std::vector<std::uint8_t> packFloat(std::span<const float> values);
std::vector<float> unpackFloat(std::span<const std::uint8_t> bytes);

}  // namespace heliograph::ktx2
