// The Data Format Descriptor, field by field, as stored in the file.
#include <gtest/gtest.h>

#include "formats/ktx2/ktx2_reader.h"
#include "formats/ktx2/ktx2_writer.h"
#include "formats/ktx2/vk_format.h"
#include "pipeline/core/error.h"
#include "tests/formats/ktx2/ktx2_test_textures.h"

namespace heliograph::ktx2 {
namespace {

using test::u32At;

struct SampleExpect {
    std::uint32_t bitOffset, bitLengthMinus1, channelType, lower, upper;
};

struct DfdExpect {
    std::uint32_t vkFormat, transfer, bytesPlane0;
    std::vector<SampleExpect> samples;
};

// Checks the DFD of a file holding `e.vkFormat`; returns the DFD's offset in the file.
std::size_t checkDfd(const DfdExpect& e) {
    SCOPED_TRACE(formatName(e.vkFormat));
    const auto file = encode(test::makeTexture(e.vkFormat, 4, 4, 1, 1));
    const std::size_t dfd = u32At(file, 48);
    const std::uint32_t blockSize = 24 + 16 * static_cast<std::uint32_t>(e.samples.size());
    EXPECT_EQ(u32At(file, 52), 4 + blockSize);
    EXPECT_EQ(u32At(file, dfd), 4 + blockSize);  // dfdTotalSize
    const std::size_t b = dfd + 4;
    EXPECT_EQ(u32At(file, b) & 0x1FFFF, 0u);                   // vendorId: Khronos
    EXPECT_EQ(u32At(file, b) >> 17, 0u);                       // descriptorType: basic
    EXPECT_EQ(u32At(file, b + 4) & 0xFFFF, 2u);                // versionNumber
    EXPECT_EQ(u32At(file, b + 4) >> 16, blockSize);            // descriptorBlockSize
    EXPECT_EQ(file[b + 8], 1u);                                // colorModel RGBSDA
    EXPECT_EQ(file[b + 9], 1u);                                // colorPrimaries BT709
    EXPECT_EQ(file[b + 10], e.transfer);                       // transferFunction
    EXPECT_EQ(file[b + 11], 0u);                               // flags: alpha straight
    EXPECT_EQ(u32At(file, b + 12), 0u);                        // texelBlockDimension0..3 (1x1x1x1)
    EXPECT_EQ(file[b + 16], e.bytesPlane0);                    // bytesPlane0
    for (int i = 17; i < 24; ++i) EXPECT_EQ(file[b + i], 0u);  // bytesPlane1..7
    for (std::size_t s = 0; s < e.samples.size(); ++s) {
        SCOPED_TRACE(s);
        const std::size_t at = b + 24 + 16 * s;
        const std::uint32_t w = u32At(file, at);
        EXPECT_EQ(w & 0xFFFF, e.samples[s].bitOffset);
        EXPECT_EQ((w >> 16) & 0xFF, e.samples[s].bitLengthMinus1);
        EXPECT_EQ(w >> 24, e.samples[s].channelType);
        EXPECT_EQ(u32At(file, at + 4), 0u);  // samplePosition0..3
        EXPECT_EQ(u32At(file, at + 8), e.samples[s].lower);
        EXPECT_EQ(u32At(file, at + 12), e.samples[s].upper);
    }
    return dfd;
}

constexpr std::uint32_t kMinusOne = 0xBF800000u, kOne = 0x3F800000u;  // -1.0f, 1.0f

TEST(Ktx2Dfd, Rgba16Float) {
    checkDfd({format::R16G16B16A16_SFLOAT,
              1,
              8,
              {{0, 15, 0xC0, kMinusOne, kOne},
               {16, 15, 0xC1, kMinusOne, kOne},
               {32, 15, 0xC2, kMinusOne, kOne},
               {48, 15, 0xCF, kMinusOne, kOne}}});
}

TEST(Ktx2Dfd, Rg16Float) {
    checkDfd(
        {format::R16G16_SFLOAT, 1, 4, {{0, 15, 0xC0, kMinusOne, kOne}, {16, 15, 0xC1, kMinusOne, kOne}}});
}

TEST(Ktx2Dfd, Rgba32Float) {
    checkDfd({format::R32G32B32A32_SFLOAT,
              1,
              16,
              {{0, 31, 0xC0, kMinusOne, kOne},
               {32, 31, 0xC1, kMinusOne, kOne},
               {64, 31, 0xC2, kMinusOne, kOne},
               {96, 31, 0xCF, kMinusOne, kOne}}});
}

TEST(Ktx2Dfd, Rgba8SrgbHasSrgbTransferAndLinearAlpha) {
    checkDfd({format::R8G8B8A8_SRGB,
              2,
              4,
              {{0, 7, 0x00, 0, 255}, {8, 7, 0x01, 0, 255}, {16, 7, 0x02, 0, 255}, {24, 7, 0x1F, 0, 255}}});
}

TEST(Ktx2Dfd, Rgba8UnormIsLinear) {
    checkDfd({format::R8G8B8A8_UNORM,
              1,
              4,
              {{0, 7, 0x00, 0, 255}, {8, 7, 0x01, 0, 255}, {16, 7, 0x02, 0, 255}, {24, 7, 0x0F, 0, 255}}});
}

TEST(Ktx2Dfd, R16FloatAndR32Float) {
    checkDfd({format::R16_SFLOAT, 1, 2, {{0, 15, 0xC0, kMinusOne, kOne}}});
    checkDfd({format::R32_SFLOAT, 1, 4, {{0, 31, 0xC0, kMinusOne, kOne}}});
}

// The reader holds the DFD to the vkFormat: a file whose DFD says something else is refused.
TEST(Ktx2Dfd, DecodeRejectsADfdThatContradictsTheFormat) {
    const auto good = encode(test::makeTexture(format::R8G8B8A8_UNORM, 4, 4, 1, 1));
    const std::size_t b = u32At(good, 48) + 4;
    auto mutated = [&](std::size_t at, std::uint8_t value) {
        auto file = good;
        file[at] = value;
        return file;
    };
    EXPECT_NO_THROW(decode(good, "good.ktx2"));
    EXPECT_THROW(decode(mutated(b + 10, 2), "srgb.ktx2"), InputError);          // transfer sRGB on a UNORM
    EXPECT_THROW(decode(mutated(b + 8, 166), "uastc.ktx2"), InputError);        // colour model
    EXPECT_THROW(decode(mutated(b + 16, 8), "plane.ktx2"), InputError);         // bytesPlane0
    EXPECT_THROW(decode(mutated(b + 24 + 3, 0x80), "float.ktx2"), InputError);  // first sample says float
    EXPECT_THROW(decode(mutated(b + 24 + 16 * 3 + 3, 0x01), "chan.ktx2"), InputError);  // alpha says G
    EXPECT_THROW(decode(mutated(b + 4, 1), "version.ktx2"), InputError);                // versionNumber
    EXPECT_THROW(decode(mutated(b - 4, 7), "total.ktx2"), InputError);                  // dfdTotalSize
    EXPECT_NO_THROW(decode(mutated(b + 9, 0), "primaries.ktx2"));  // unspecified primaries: fine
}

}  // namespace
}  // namespace heliograph::ktx2
