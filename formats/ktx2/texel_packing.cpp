#include "formats/ktx2/texel_packing.h"

#include <bit>
#include <stdexcept>

#include <Imath/half.h>

namespace heliograph::ktx2 {

std::vector<std::uint8_t> packHalf(std::span<const float> values) {
    std::vector<std::uint8_t> out;
    out.reserve(values.size() * 2);
    for (float v : values) {
        const std::uint16_t bits = Imath::half(v).bits();  // Imath rounds to nearest even, overflows to Inf
        out.push_back(static_cast<std::uint8_t>(bits));
        out.push_back(static_cast<std::uint8_t>(bits >> 8));
    }
    return out;
}

std::vector<float> unpackHalf(std::span<const std::uint8_t> bytes) {
    if (bytes.size() % 2 != 0) throw std::invalid_argument("unpackHalf: odd byte count");
    std::vector<float> out;
    out.reserve(bytes.size() / 2);
    for (std::size_t i = 0; i < bytes.size(); i += 2) {
        Imath::half h;
        h.setBits(static_cast<std::uint16_t>(bytes[i] | (bytes[i + 1] << 8)));
        out.push_back(static_cast<float>(h));
    }
    return out;
}

std::vector<std::uint8_t> packFloat(std::span<const float> values) {
    std::vector<std::uint8_t> out;
    out.reserve(values.size() * 4);
    for (float v : values) {
        const auto bits = std::bit_cast<std::uint32_t>(v);
        for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(bits >> (8 * i)));
    }
    return out;
}

std::vector<float> unpackFloat(std::span<const std::uint8_t> bytes) {
    if (bytes.size() % 4 != 0) throw std::invalid_argument("unpackFloat: byte count not a multiple of 4");
    std::vector<float> out;
    out.reserve(bytes.size() / 4);
    for (std::size_t i = 0; i < bytes.size(); i += 4) {
        std::uint32_t bits = 0;
        for (int b = 3; b >= 0; --b) bits = (bits << 8) | bytes[i + b];
        out.push_back(std::bit_cast<float>(bits));
    }
    return out;
}

}  // namespace heliograph::ktx2
