// Half and float packing: rounding, range, exact inverse.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "formats/ktx2/texel_packing.h"

namespace heliograph::ktx2 {
namespace {

std::uint16_t halfBits(float v) {
    const float in[1] = {v};
    auto bytes = packHalf(in);
    return static_cast<std::uint16_t>(bytes[0] | bytes[1] << 8);
}

TEST(TexelPacking, HalfBitPatternsAreLittleEndianIeee) {
    EXPECT_EQ(halfBits(1.0f), 0x3C00);
    EXPECT_EQ(halfBits(-2.0f), 0xC000);
    EXPECT_EQ(halfBits(0.0f), 0x0000);
    EXPECT_EQ(halfBits(65504.0f), 0x7BFF);               // largest finite half
    EXPECT_EQ(halfBits(std::ldexp(1.0f, -24)), 0x0001);  // smallest subnormal
}

TEST(TexelPacking, HalfRoundsToNearestEven) {
    EXPECT_EQ(halfBits(1.0f + std::ldexp(1.0f, -11)), 0x3C00);      // tie: down to even
    EXPECT_EQ(halfBits(1.0f + 3 * std::ldexp(1.0f, -11)), 0x3C02);  // tie: up to even
    EXPECT_EQ(halfBits(1.0f + std::ldexp(1.2f, -11)), 0x3C01);      // above the tie: nearest
}

TEST(TexelPacking, BeyondHalfRangeBecomesInfinity) {
    EXPECT_EQ(halfBits(1e5f), 0x7C00);
    EXPECT_EQ(halfBits(-1e6f), 0xFC00);
    EXPECT_EQ(halfBits(65519.0f), 0x7BFF);  // still rounds to the largest finite value
    EXPECT_EQ(halfBits(65520.0f), 0x7C00);  // the first value that rounds to Inf
    EXPECT_TRUE(std::isnan(unpackHalf(packHalf(std::vector<float>{std::nanf("")}))[0]));
}

TEST(TexelPacking, EveryHalfUnpacksAndRepacksToItself) {
    std::vector<std::uint8_t> all;
    for (std::uint32_t bits = 0; bits < 0x10000; ++bits) {
        if ((bits & 0x7C00) == 0x7C00 && (bits & 0x03FF) != 0) continue;  // NaN payloads need not survive
        all.push_back(static_cast<std::uint8_t>(bits));
        all.push_back(static_cast<std::uint8_t>(bits >> 8));
    }
    EXPECT_EQ(packHalf(unpackHalf(all)), all);
    EXPECT_THROW(unpackHalf(std::vector<std::uint8_t>(3)), std::invalid_argument);
}

TEST(TexelPacking, FloatRoundTripIsBitExact) {
    std::vector<float> values = {0.0f,
                                 -0.0f,
                                 1.0f,
                                 3.4e38f,
                                 std::numeric_limits<float>::denorm_min(),
                                 std::numeric_limits<float>::infinity(),
                                 -1e-20f};
    auto bytes = packFloat(values);
    ASSERT_EQ(bytes.size(), values.size() * 4);
    EXPECT_EQ(bytes[8], 0x00);
    EXPECT_EQ(bytes[11], 0x3F);  // 1.0f = 0x3F800000, little-endian
    auto back = unpackFloat(bytes);
    for (std::size_t i = 0; i < values.size(); ++i) EXPECT_EQ(std::memcmp(&back[i], &values[i], 4), 0) << i;
    EXPECT_THROW(unpackFloat(std::vector<std::uint8_t>(6)), std::invalid_argument);
}

}  // namespace
}  // namespace heliograph::ktx2
