// decode() refuses every inconsistency with an InputError naming the file, without reading out
// of range or allocating what the file cannot back.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "formats/ktx2/ktx2_reader.h"
#include "formats/ktx2/ktx2_writer.h"
#include "formats/ktx2/vk_format.h"
#include "pipeline/core/error.h"
#include "tests/formats/ktx2/ktx2_test_textures.h"
#include "tests/support/test_paths.h"

namespace heliograph::ktx2 {
namespace {

using test::setU32;
using test::setU64;
using test::u32At;

// decode() must throw an InputError whose one-line message starts with the file name; returns it.
std::string refusal(const std::vector<std::uint8_t>& file, const std::string& name = "bad.ktx2") {
    try {
        decode(file, name);
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.rfind(name + ": ", 0), 0u) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
        return what;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "not an InputError: " << e.what();
        return {};
    }
    ADD_FAILURE() << "accepted";
    return {};
}

std::vector<std::uint8_t> goodFile() {
    Texture t = test::makeTexture(format::R16G16B16A16_SFLOAT, 8, 8, 6, 4);
    t.keyValues["heliograph.kind"] = "prefiltered";
    return encode(t);
}

constexpr std::size_t kLevelIndex = 80;

TEST(Ktx2DecodeErrors, EveryTruncationIsRefused) {
    const auto file = goodFile();
    ASSERT_NO_THROW(decode(file, "good.ktx2"));
    for (std::size_t size = 0; size < file.size(); ++size) {
        SCOPED_TRACE(size);
        refusal(std::vector<std::uint8_t>(file.begin(), file.begin() + size));
    }
}

TEST(Ktx2DecodeErrors, WrongIdentifier) {
    const auto good = goodFile();
    for (std::size_t i = 0; i < 12; ++i) {
        auto file = good;
        file[i] ^= 0x20;
        EXPECT_NE(refusal(file).find("identifier"), std::string::npos);
    }
    // A KTX 1.1 identifier is a different file format.
    auto ktx1 = good;
    ktx1[5] = '1';
    ktx1[6] = '1';
    refusal(ktx1);
}

TEST(Ktx2DecodeErrors, LevelByteLengthMismatch) {
    const auto good = goodFile();
    for (std::uint32_t level : {0u, 2u, 3u}) {
        auto file = good;
        const std::size_t entry = kLevelIndex + 24 * level;
        const std::uint64_t length = test::u64At(file, entry + 8) - 8;
        setU64(file, entry + 8, length);
        setU64(file, entry + 16, length);
        EXPECT_NE(refusal(file).find("byteLength"), std::string::npos);
    }
    auto file = good;
    setU64(file, kLevelIndex + 16, test::u64At(file, kLevelIndex + 16) + 1);  // uncompressedByteLength only
    EXPECT_NE(refusal(file).find("uncompressedByteLength"), std::string::npos);
}

TEST(Ktx2DecodeErrors, OffsetsPastTheEnd) {
    const auto good = goodFile();
    auto levelAt = [&](std::uint64_t offset) {
        auto file = good;
        setU64(file, kLevelIndex, offset);
        return file;
    };
    EXPECT_NE(refusal(levelAt(good.size())).find("past the end"), std::string::npos);
    refusal(levelAt((good.size() + 64) / 16 * 16));
    refusal(levelAt(0xFFFFFFFFFFFFFFF0ull));  // offset + length wraps around 2^64
    auto field32 = [&](std::size_t at, std::uint32_t v) {
        auto file = good;
        setU32(file, at, v);
        return file;
    };
    refusal(field32(48, static_cast<std::uint32_t>(good.size())));  // dfdByteOffset
    refusal(field32(48, 0xFFFFFFF0u));
    refusal(field32(52, 0xFFFFFFF0u));                                  // dfdByteLength
    refusal(field32(56, static_cast<std::uint32_t>(good.size()) - 2));  // kvdByteOffset
    refusal(field32(60, 0xFFFFFFFFu));                                  // kvdByteLength
}

TEST(Ktx2DecodeErrors, MisalignedLevel) {
    auto file = goodFile();
    setU64(file, kLevelIndex, test::u64At(file, kLevelIndex) - 4);  // RGBA16F levels align to 8
    EXPECT_NE(refusal(file).find("aligned"), std::string::npos);
}

// Each part passes the bounds checks alone; together they claim the same bytes twice.
TEST(Ktx2DecodeErrors, OverlappingParts) {
    const auto good = goodFile();
    auto file = good;
    setU64(file, kLevelIndex + 24, test::u64At(good, kLevelIndex));  // level 1 inside level 0
    EXPECT_NE(refusal(file).find("overlaps"), std::string::npos);
    file = good;
    setU64(file, kLevelIndex + 24 * 3, u32At(good, 48) / 8 * 8);  // level 3 over the DFD
    EXPECT_NE(refusal(file).find("overlaps"), std::string::npos);
    file = good;
    setU64(file, kLevelIndex + 24 * 3, 80);  // level 3 over the level index
    EXPECT_NE(refusal(file).find("overlaps"), std::string::npos);
    file = good;
    setU32(file, 56, u32At(good, 48));  // key/value data at the DFD's offset
    refusal(file);
}

TEST(Ktx2DecodeErrors, AbsurdDimensionsAreRefusedWithoutAllocating) {
    // 2^31 x 2^31 RGBA16F is 2^65 bytes: the level size itself does not fit 64 bits.
    auto file = encode(test::makeTexture(format::R16G16B16A16_SFLOAT, 1, 1, 1, 1));
    setU32(file, 20, 0x80000000u);
    setU32(file, 24, 0x80000000u);
    refusal(file);
    // 2^31 x 2^31 R16F is 2^63 bytes: representable, and declared consistently, but far past
    // the end of the file. A bad_alloc here would mean the reader believed the header.
    auto consistent = encode(test::makeTexture(format::R16_SFLOAT, 1, 1, 1, 1));
    setU32(consistent, 20, 0x80000000u);
    setU32(consistent, 24, 0x80000000u);
    setU64(consistent, kLevelIndex + 8, 1ull << 63);
    setU64(consistent, kLevelIndex + 16, 1ull << 63);
    EXPECT_NE(refusal(consistent).find("past the end"), std::string::npos);
    // A 65536^2 cube declared in a tiny file, every level's length consistent.
    auto cube = encode(test::makeTexture(format::R32G32B32A32_SFLOAT, 1, 1, 6, 1));
    setU32(cube, 20, 65536);
    setU32(cube, 24, 65536);
    setU64(cube, kLevelIndex + 8, 65536ull * 65536 * 16 * 6);
    setU64(cube, kLevelIndex + 16, 65536ull * 65536 * 16 * 6);
    refusal(cube);
}

TEST(Ktx2DecodeErrors, UnsupportedOrInconsistentHeaderFields) {
    const auto good = goodFile();
    auto field = [&](std::size_t at, std::uint32_t v) {
        auto file = good;
        setU32(file, at, v);
        return file;
    };
    EXPECT_NE(refusal(field(12, 122)).find("vkFormat"), std::string::npos);  // B10G11R11: not ours
    refusal(field(12, 0));
    refusal(field(12, format::R32G32B32A32_SFLOAT));  // a different format: sizes and DFD disagree
    EXPECT_NE(refusal(field(16, 4)).find("typeSize"), std::string::npos);
    refusal(field(20, 0));  // pixelWidth
    refusal(field(24, 0));  // pixelHeight 0: a 1D texture
    refusal(field(24, 4));  // a non-square cube
    refusal(field(28, 1));  // pixelDepth
    refusal(field(32, 2));  // layerCount
    refusal(field(36, 3));  // faceCount
    refusal(field(36, 1));  // a cube's data read as 2D: level sizes disagree
    refusal(field(40, 5));  // more levels than 8x8 has
    refusal(field(44, 2));  // Zstandard supercompression
    auto sgd = good;
    setU64(sgd, 72, 16);
    refusal(sgd);
}

TEST(Ktx2DecodeErrors, BadKeyValueData) {
    Texture t = test::makeTexture(format::R32_SFLOAT, 4, 4, 1, 1);
    const auto good = encode(t);
    const std::size_t kvd = u32At(good, 56);
    auto file = good;
    setU32(file, kvd, 0xFFFF);  // first entry longer than the key/value data
    refusal(file);
    file = good;
    setU32(file, kvd, 3);  // "KTX" with no NUL within the entry
    refusal(file);
    file = good;
    file[kvd + 4] = 0;  // empty key
    refusal(file);

    // Entries are "KTXwriter" then "b"; turning the first key into "b\0..." (same entry length)
    // makes two entries with one key.
    t.keyValues["b"] = "x";
    auto dup = encode(t);
    const std::size_t first = u32At(dup, 56);
    dup[first + 4] = 'b';
    dup[first + 5] = 0;
    EXPECT_NE(refusal(dup).find("duplicate"), std::string::npos);
}

TEST(Ktx2DecodeErrors, IncompleteCubeIsRefused) {
    // Written by hand: the encoder refuses to produce one.
    Texture t = test::makeTexture(format::R32_SFLOAT, 4, 4, 1, 1);
    t.keyValues["KTXcubemapIncompletX"] = "1";
    auto file = encode(t);
    const std::string name = "KTXcubemapIncompletX";
    auto it = std::search(file.begin(), file.end(), name.begin(), name.end());
    ASSERT_NE(it, file.end());
    it[19] = 'e';
    refusal(file);
}

TEST(Ktx2DecodeErrors, LevelCountZeroMeansOneStoredLevel) {
    auto file = encode(test::makeTexture(format::R8G8B8A8_UNORM, 8, 8, 1, 1));
    setU32(file, 40, 0);
    Texture t = decode(file, "zero.ktx2");
    EXPECT_EQ(t.levelCount, 1u);
    EXPECT_EQ(t.levels.size(), 1u);
}

TEST(Ktx2DecodeErrors, ReadFileNamesTheMissingFile) {
    const auto dir = heliograph::test::scratchDir();
    try {
        readFile(dir / "absent.ktx2");
        ADD_FAILURE() << "accepted a missing file";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().file, (dir / "absent.ktx2").string());
    }
    EXPECT_THROW(readFile(dir), InputError);  // a directory
}

}  // namespace
}  // namespace heliograph::ktx2
