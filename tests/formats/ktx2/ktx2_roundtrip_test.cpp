// encode -> decode gives back exactly what went in, for every format, 2D and cube, with mips.
#include <gtest/gtest.h>

#include "formats/ktx2/ktx2_reader.h"
#include "formats/ktx2/ktx2_writer.h"
#include "formats/ktx2/texel_packing.h"
#include "formats/ktx2/vk_format.h"
#include "tests/formats/ktx2/ktx2_test_textures.h"
#include "tests/support/test_paths.h"

namespace heliograph::ktx2 {
namespace {

void expectSame(const Texture& a, const Texture& b) {
    EXPECT_EQ(a.vkFormat, b.vkFormat);
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
    EXPECT_EQ(a.faceCount, b.faceCount);
    EXPECT_EQ(a.levelCount, b.levelCount);
    ASSERT_EQ(a.levels.size(), b.levels.size());
    for (std::size_t i = 0; i < a.levels.size(); ++i) EXPECT_EQ(a.levels[i], b.levels[i]) << "level " << i;
}

class Ktx2RoundTrip : public ::testing::TestWithParam<std::uint32_t> {};

TEST_P(Ktx2RoundTrip, TwoDimensionalWithFullMipChain) {
    Texture t =
        test::makeTexture(GetParam(), 37, 12, 1, maxLevelCount(37, 12));  // odd sizes: 37 -> 18 -> 9 ...
    t.keyValues["KTXorientation"] = "rd";
    Texture back = decode(encode(t), "2d.ktx2");
    expectSame(t, back);
    EXPECT_EQ(back.keyValues.at("KTXorientation"), "rd");
    EXPECT_EQ(back.keyValues.at("KTXwriter"), writerName());
}

TEST_P(Ktx2RoundTrip, CubeWithMips) {
    Texture t = test::makeTexture(GetParam(), 16, 16, 6, 5, 7);
    expectSame(t, decode(encode(t), "cube.ktx2"));
}

TEST_P(Ktx2RoundTrip, SingleLevelSingleTexel) {
    Texture t = test::makeTexture(GetParam(), 1, 1, 1, 1, 3);
    expectSame(t, decode(encode(t), "texel.ktx2"));
}

TEST_P(Ktx2RoundTrip, ThroughAFile) {
    const auto dir = heliograph::test::scratchDir();
    Texture t = test::makeTexture(GetParam(), 8, 8, 6, 4, 11);
    writeFile(dir / "t.ktx2", t);
    expectSame(t, readFile(dir / "t.ktx2"));
    int entries = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++entries;
    EXPECT_EQ(entries, 1);  // the temporary name is gone
}

INSTANTIATE_TEST_SUITE_P(AllFormats, Ktx2RoundTrip,
                         ::testing::Values(format::R16G16_SFLOAT, format::R16G16B16A16_SFLOAT,
                                           format::R32G32B32A32_SFLOAT, format::R32G32_SFLOAT,
                                           format::R8G8B8A8_UNORM, format::R8G8B8A8_SRGB, format::R32_SFLOAT,
                                           format::R16_SFLOAT, format::R16G16B16_SFLOAT,
                                           format::R32G32B32_SFLOAT),
                         [](const auto& info) { return formatName(info.param); });

TEST(Ktx2Codec, HalfTexelsSurviveAsFloats) {
    Texture t;
    t.vkFormat = format::R16G16B16A16_SFLOAT;
    t.width = 2;
    t.height = 1;
    const std::vector<float> texels = {0.5f, 1.0f, 2.0f, 1.0f, 65504.0f, -0.25f, 0.0f, 1.0f};
    t.levels.push_back(packHalf(texels));
    Texture back = decode(encode(t), "half.ktx2");
    EXPECT_EQ(unpackHalf(back.levels[0]), texels);
}

TEST(Ktx2Codec, KeyValuesRoundTripAndWriterIsOurs) {
    Texture t = test::makeTexture(format::R32_SFLOAT, 4, 4, 1, 1);
    t.keyValues = {{"heliograph.sh", "0.1 0.2 0.3"}, {"a", ""}, {"KTXwriter", "someone else"}};
    Texture back = decode(encode(t), "kv.ktx2");
    EXPECT_EQ(back.keyValues.size(), 3u);
    EXPECT_EQ(back.keyValues.at("heliograph.sh"), "0.1 0.2 0.3");
    EXPECT_EQ(back.keyValues.at("a"), "");
    EXPECT_EQ(back.keyValues.at("KTXwriter"), writerName());
    EXPECT_EQ(std::string(writerName()).rfind("heliograph ", 0), 0u);
}

TEST(Ktx2Codec, EncodeRejectsInconsistentTextures) {
    const Texture good = test::makeTexture(format::R16G16B16A16_SFLOAT, 8, 8, 6, 4);
    EXPECT_NO_THROW(encode(good));
    auto broken = [&](auto change) {
        Texture t = good;
        change(t);
        return t;
    };
    EXPECT_THROW(encode(broken([](Texture& t) { t.vkFormat = 122; })), std::invalid_argument);
    EXPECT_THROW(encode(broken([](Texture& t) { t.faceCount = 2; })), std::invalid_argument);
    EXPECT_THROW(encode(broken([](Texture& t) { t.levelCount = 3; })), std::invalid_argument);
    EXPECT_THROW(encode(broken([](Texture& t) { t.levels[2].pop_back(); })), std::invalid_argument);
    EXPECT_THROW(encode(broken([](Texture& t) { t.width = 0; })), std::invalid_argument);
    EXPECT_THROW(encode(broken([](Texture& t) { t.keyValues["KTXcubemapIncomplete"] = "x"; })),
                 std::invalid_argument);
    EXPECT_THROW(encode(broken([](Texture& t) { t.keyValues[std::string("a\0b", 3)] = "x"; })),
                 std::invalid_argument);
    EXPECT_THROW(encode(test::makeTexture(format::R32_SFLOAT, 8, 4, 1, 5)),
                 std::invalid_argument);  // 8x4 has 4
    EXPECT_THROW(encode(test::makeTexture(format::R32_SFLOAT, 8, 4, 6, 1)),
                 std::invalid_argument);  // not square
}

}  // namespace
}  // namespace heliograph::ktx2
