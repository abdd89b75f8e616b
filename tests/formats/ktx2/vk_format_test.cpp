// The format table: texel sizes, names, level sizes.
#include <gtest/gtest.h>

#include <stdexcept>

#include "formats/ktx2/vk_format.h"

namespace heliograph::ktx2 {
namespace {

TEST(VkFormat, TexelSizesAndComponentSizes) {
    struct Expect {
        std::uint32_t format, bytes, typeSize;
        const char* name;
    };
    for (const Expect& e : {Expect{83, 4, 2, "R16G16_SFLOAT"}, Expect{97, 8, 2, "R16G16B16A16_SFLOAT"},
                            Expect{109, 16, 4, "R32G32B32A32_SFLOAT"}, Expect{103, 8, 4, "R32G32_SFLOAT"},
                            Expect{37, 4, 1, "R8G8B8A8_UNORM"}, Expect{43, 4, 1, "R8G8B8A8_SRGB"},
                            Expect{100, 4, 4, "R32_SFLOAT"}, Expect{76, 2, 2, "R16_SFLOAT"},
                            Expect{90, 6, 2, "R16G16B16_SFLOAT"}, Expect{106, 12, 4, "R32G32B32_SFLOAT"}}) {
        SCOPED_TRACE(e.name);
        EXPECT_EQ(bytesPerTexel(e.format), e.bytes);
        EXPECT_EQ(formatInfo(e.format).componentBytes, e.typeSize);
        EXPECT_EQ(formatName(e.format), e.name);
    }
}

TEST(VkFormat, UnsupportedFormatsThrowExceptInNames) {
    EXPECT_THROW(bytesPerTexel(0), std::invalid_argument);
    EXPECT_THROW(bytesPerTexel(122), std::invalid_argument);  // B10G11R11_UFLOAT_PACK32: not (yet) handled
    EXPECT_FALSE(findFormat(131).has_value());
    EXPECT_EQ(formatName(122), "VK_FORMAT_122");
    EXPECT_THROW(levelByteSize(1234, 4, 4, 1, 0), std::invalid_argument);
}

TEST(VkFormat, LevelSizesHalveAndStopAtOne) {
    EXPECT_EQ(levelByteSize(format::R16G16B16A16_SFLOAT, 256, 256, 6, 0), 256u * 256 * 8 * 6);
    EXPECT_EQ(levelByteSize(format::R16G16B16A16_SFLOAT, 256, 256, 6, 3), 32u * 32 * 8 * 6);
    EXPECT_EQ(levelByteSize(format::R16G16_SFLOAT, 128, 32, 1, 6), 2u * 1 * 4);  // 128>>6 = 2, 32>>6 -> 1
    EXPECT_EQ(levelByteSize(format::R32_SFLOAT, 5, 3, 1, 1), 2u * 1 * 4);        // odd sizes round down
    EXPECT_EQ(levelByteSize(format::R32_SFLOAT, 5, 3, 1, 40), 4u);
    EXPECT_THROW(levelByteSize(format::R32G32B32A32_SFLOAT, 0xFFFFFFFFu, 0xFFFFFFFFu, 6, 0),
                 std::overflow_error);
}

TEST(VkFormat, MaxLevelCountIsAFullChain) {
    EXPECT_EQ(maxLevelCount(1, 1), 1u);
    EXPECT_EQ(maxLevelCount(256, 256), 9u);
    EXPECT_EQ(maxLevelCount(255, 3), 8u);
    EXPECT_EQ(maxLevelCount(1024, 512), 11u);
    EXPECT_EQ(maxLevelCount(0x80000000u, 1), 32u);
}

}  // namespace
}  // namespace heliograph::ktx2
