#include "tests/formats/ktx2/ktx2_test_textures.h"

#include "formats/ktx2/vk_format.h"

namespace heliograph::ktx2::test {

Texture makeTexture(std::uint32_t vkFormat, std::uint32_t width, std::uint32_t height, std::uint32_t faces,
                    std::uint32_t levels, std::uint32_t seed) {
    Texture t;
    t.vkFormat = vkFormat;
    t.width = width;
    t.height = height;
    t.faceCount = faces;
    t.levelCount = levels;
    for (std::uint32_t i = 0; i < levels; ++i) {
        std::vector<std::uint8_t> level(levelByteSize(vkFormat, width, height, faces, i));
        std::uint32_t state = seed * 2654435761u + i * 40503u + 1u;
        for (auto& b : level) {
            state = state * 1664525u + 1013904223u;  // LCG: cheap, deterministic, all byte values
            b = static_cast<std::uint8_t>(state >> 24);
        }
        t.levels.push_back(std::move(level));
    }
    return t;
}

std::uint32_t u32At(std::span<const std::uint8_t> bytes, std::size_t at) {
    return std::uint32_t(bytes[at]) | std::uint32_t(bytes[at + 1]) << 8 | std::uint32_t(bytes[at + 2]) << 16 |
           std::uint32_t(bytes[at + 3]) << 24;
}

std::uint64_t u64At(std::span<const std::uint8_t> bytes, std::size_t at) {
    return std::uint64_t(u32At(bytes, at)) | std::uint64_t(u32At(bytes, at + 4)) << 32;
}

void setU32(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

void setU64(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint64_t v) {
    setU32(bytes, at, static_cast<std::uint32_t>(v));
    setU32(bytes, at + 4, static_cast<std::uint32_t>(v >> 32));
}

LevelEntry levelEntry(std::span<const std::uint8_t> bytes, std::uint32_t level) {
    const std::size_t at = 80 + 24 * level;
    return {u64At(bytes, at), u64At(bytes, at + 8), u64At(bytes, at + 16)};
}

}  // namespace heliograph::ktx2::test
