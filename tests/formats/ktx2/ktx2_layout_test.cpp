// The bytes of an encoded file, read by hand against the KTX 2.0 specification: header fields,
// index, level order and alignment, key/value layout.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <string>

#include "formats/ktx2/ktx2_writer.h"
#include "formats/ktx2/vk_format.h"
#include "tests/formats/ktx2/ktx2_test_textures.h"

namespace heliograph::ktx2 {
namespace {

using test::u32At;
using test::u64At;

TEST(Ktx2Layout, HeaderFields) {
    const Texture t = test::makeTexture(format::R16G16B16A16_SFLOAT, 64, 64, 6, 7);
    const auto file = encode(t);
    const std::uint8_t identifier[12] = {0xAB, 'K', 'T', 'X', ' ', '2', '0', 0xBB, '\r', '\n', 0x1A, '\n'};
    ASSERT_GE(file.size(), 80u);
    EXPECT_TRUE(std::equal(identifier, identifier + 12, file.begin()));
    EXPECT_EQ(u32At(file, 12), 97u);  // vkFormat
    EXPECT_EQ(u32At(file, 16), 2u);   // typeSize: 16-bit components
    EXPECT_EQ(u32At(file, 20), 64u);  // pixelWidth
    EXPECT_EQ(u32At(file, 24), 64u);  // pixelHeight
    EXPECT_EQ(u32At(file, 28), 0u);   // pixelDepth
    EXPECT_EQ(u32At(file, 32), 0u);   // layerCount
    EXPECT_EQ(u32At(file, 36), 6u);   // faceCount
    EXPECT_EQ(u32At(file, 40), 7u);   // levelCount
    EXPECT_EQ(u32At(file, 44), 0u);   // supercompressionScheme
    // The DFD follows the level index directly; the key/value data follows the DFD.
    const std::uint32_t dfdOffset = u32At(file, 48), dfdLength = u32At(file, 52);
    EXPECT_EQ(dfdOffset, 80u + 24u * 7);
    EXPECT_EQ(dfdLength, 4u + 24u + 16u * 4);
    EXPECT_EQ(u32At(file, dfdOffset), dfdLength);  // dfdTotalSize
    EXPECT_EQ(u32At(file, 56), dfdOffset + dfdLength);
    EXPECT_GT(u32At(file, 60), 0u);
    EXPECT_EQ(u64At(file, 64), 0u);  // no supercompression global data
    EXPECT_EQ(u64At(file, 72), 0u);
}

TEST(Ktx2Layout, TypeSizeFollowsTheComponentType) {
    EXPECT_EQ(u32At(encode(test::makeTexture(format::R8G8B8A8_SRGB, 4, 4, 1, 1)), 16), 1u);
    EXPECT_EQ(u32At(encode(test::makeTexture(format::R16G16_SFLOAT, 4, 4, 1, 1)), 16), 2u);
    EXPECT_EQ(u32At(encode(test::makeTexture(format::R32G32B32A32_SFLOAT, 4, 4, 1, 1)), 16), 4u);
}

// Level 0 first in the index, smallest mip first in the data, every level aligned to
// lcm(texel size, 4), no gaps beyond that padding, and the data is the level's bytes.
void checkLevels(std::uint32_t vkFormat, std::uint32_t width, std::uint32_t height, std::uint32_t faces) {
    SCOPED_TRACE(formatName(vkFormat) + " " + std::to_string(width) + "x" + std::to_string(height));
    const std::uint32_t levels = maxLevelCount(width, height);
    const Texture t = test::makeTexture(vkFormat, width, height, faces, levels);
    const auto file = encode(t);
    const std::uint64_t alignment = std::lcm<std::uint64_t, std::uint64_t>(bytesPerTexel(vkFormat), 4);
    const std::uint64_t kvdEnd = std::uint64_t(u32At(file, 56)) + u32At(file, 60);
    std::uint64_t previousEnd = kvdEnd;
    for (std::uint32_t i = levels; i-- > 0;) {  // file order: smallest first
        const auto e = test::levelEntry(file, i);
        EXPECT_EQ(e.length, levelByteSize(vkFormat, width, height, faces, i));
        EXPECT_EQ(e.uncompressed, e.length);
        EXPECT_EQ(e.offset % alignment, 0u) << "level " << i;
        EXPECT_GE(e.offset, previousEnd) << "level " << i << " overlaps the one before";
        EXPECT_LT(e.offset - previousEnd, alignment) << "level " << i << " has more than padding before it";
        ASSERT_LE(e.offset + e.length, file.size());
        EXPECT_TRUE(std::equal(t.levels[i].begin(), t.levels[i].end(), file.begin() + e.offset)) << i;
        previousEnd = e.offset + e.length;
    }
    EXPECT_EQ(previousEnd, file.size());  // level 0 is last, and nothing follows it
    EXPECT_LT(test::levelEntry(file, levels - 1).offset, test::levelEntry(file, 0).offset);
}

TEST(Ktx2Layout, LevelsSmallestFirstAndAligned) {
    checkLevels(format::R16G16B16A16_SFLOAT, 32, 32, 6);
    checkLevels(format::R32G32B32A32_SFLOAT, 16, 8, 1);  // 16-byte alignment
    checkLevels(format::R16_SFLOAT, 7, 5, 1);            // 2-byte texels, 4-byte alignment, odd sizes
    checkLevels(format::R16G16B16_SFLOAT, 9, 9, 6);      // 6-byte texels: lcm(6, 4) = 12
    checkLevels(format::R32G32B32_SFLOAT, 5, 3, 1);      // lcm(12, 4) = 12
    checkLevels(format::R8G8B8A8_UNORM, 3, 1, 1);
}

TEST(Ktx2Layout, CubeFacesAreConsecutiveWithinALevel) {
    // Each face of level 1 filled with its index: the level's bytes are face 0, then face 1, ...
    Texture t = test::makeTexture(format::R8G8B8A8_UNORM, 4, 4, 6, 2);
    const std::size_t faceBytes = 2 * 2 * 4;
    for (std::size_t f = 0; f < 6; ++f)
        std::fill_n(t.levels[1].begin() + f * faceBytes, faceBytes, static_cast<std::uint8_t>(f));
    const auto file = encode(t);
    const auto e = test::levelEntry(file, 1);
    for (std::size_t f = 0; f < 6; ++f)
        for (std::size_t b = 0; b < faceBytes; ++b) ASSERT_EQ(file[e.offset + f * faceBytes + b], f);
}

TEST(Ktx2Layout, KeyValuesAreSortedNulTerminatedAndPadded) {
    Texture t = test::makeTexture(format::R32_SFLOAT, 2, 2, 1, 1);
    t.keyValues = {{"zeta", "1"}, {"KTXorientation", "rd"}, {"alpha", "abcd"}, {"Beta", ""}};
    const auto file = encode(t);
    const std::uint32_t kvdOffset = u32At(file, 56), kvdLength = u32At(file, 60);
    EXPECT_EQ(kvdOffset % 4, 0u);
    EXPECT_EQ(kvdLength % 4, 0u);
    std::vector<std::string> keys;
    std::size_t at = kvdOffset;
    while (at < kvdOffset + kvdLength) {
        const std::uint32_t length = u32At(file, at);
        const std::string entry(file.begin() + at + 4, file.begin() + at + 4 + length);
        const auto nul = entry.find('\0');
        ASSERT_NE(nul, std::string::npos);
        keys.push_back(entry.substr(0, nul));
        EXPECT_EQ(entry.back(), '\0') << keys.back() << ": text values end in NUL";
        if (keys.back() == "alpha") {
            EXPECT_EQ(length, 6u + 5u);  // "alpha\0abcd\0"
        }
        const std::size_t padded = (length + 3) / 4 * 4;
        for (std::size_t p = length; p < padded; ++p) EXPECT_EQ(file[at + 4 + p], 0) << "padding";
        at += 4 + padded;
    }
    EXPECT_EQ(at, kvdOffset + kvdLength);
    // Byte-wise order: upper case sorts before lower case.
    EXPECT_EQ(keys, (std::vector<std::string>{"Beta", "KTXorientation", "KTXwriter", "alpha", "zeta"}));
}

TEST(Ktx2Layout, EncodingIsDeterministic) {
    const Texture t = test::makeTexture(format::R16G16_SFLOAT, 32, 32, 1, 6);
    EXPECT_EQ(encode(t), encode(t));
}

}  // namespace
}  // namespace heliograph::ktx2
