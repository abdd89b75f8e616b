// KTX2 writer -> reader: the input chooses a texture (format, 2D or cube, size, mip count,
// key/value pairs, texel bytes); whatever encode() accepts, decode() must read back exactly, and
// every truncation of that file must be refused with InputError. encode() may refuse only what
// its contract names (an empty key, a key holding NUL, KTXcubemapIncomplete).
#include "formats/ktx2/ktx2_reader.h"
#include "formats/ktx2/ktx2_writer.h"
#include "formats/ktx2/vk_format.h"
#include "pipeline/core/error.h"
#include "tests/fuzz/fuzz_support.h"

#include <stdexcept>

namespace heliograph::fuzz {

namespace {

// The input read front to back; past its end every byte is 0.
struct ByteSource {
    const std::uint8_t* at;
    std::size_t left;
    std::uint8_t next() { return left ? (--left, *at++) : 0; }
    std::string text(std::size_t n) {
        std::string s;
        for (std::size_t i = 0; i < n; ++i) s.push_back(static_cast<char>(next()));
        return s;
    }
};

constexpr std::uint32_t kFormats[] = {
    ktx2::format::R8G8B8A8_UNORM, ktx2::format::R8G8B8A8_SRGB,  ktx2::format::R16_SFLOAT,
    ktx2::format::R16G16_SFLOAT,  ktx2::format::R16G16B16_SFLOAT, ktx2::format::R16G16B16A16_SFLOAT,
    ktx2::format::R32_SFLOAT,     ktx2::format::R32G32_SFLOAT,  ktx2::format::R32G32B32_SFLOAT,
    ktx2::format::R32G32B32A32_SFLOAT};

// Returns whether encode() must accept it.
bool chooseTexture(ByteSource& in, ktx2::Texture& t) {
    t.vkFormat = kFormats[in.next() % std::size(kFormats)];
    t.faceCount = (in.next() & 1) ? 6 : 1;
    t.width = 1 + in.next() % 40;
    t.height = t.faceCount == 6 ? t.width : 1 + in.next() % 40;
    t.levelCount = 1 + in.next() % ktx2::maxLevelCount(t.width, t.height);
    bool valid = true;
    for (int pairs = in.next() % 4; pairs > 0; --pairs) {
        std::string key = in.text(in.next() % 10), value = in.text(in.next() % 10);
        valid = valid && !key.empty() && key.find('\0') == std::string::npos && key != "KTXcubemapIncomplete";
        t.keyValues[key] = value;
    }
    const std::size_t texelsFrom = in.left;
    for (std::uint32_t i = 0; i < t.levelCount; ++i) {
        std::vector<std::uint8_t> level(ktx2::levelByteSize(t.vkFormat, t.width, t.height, t.faceCount, i));
        for (std::size_t b = 0; b < level.size(); ++b)
            level[b] = texelsFrom ? in.at[b % in.left] : static_cast<std::uint8_t>(b);
        t.levels.push_back(std::move(level));
    }
    return valid;
}

}  // namespace

int ktx2RoundTrip(const std::uint8_t* data, std::size_t size) {
    ByteSource in{data, size};
    ktx2::Texture t;
    const bool valid = chooseTexture(in, t);
    std::vector<std::uint8_t> file;
    try {
        file = ktx2::encode(t);
    } catch (const std::invalid_argument&) {
        if (valid) __builtin_trap();  // refused a texture its contract accepts
        return 0;
    }
    if (!valid) __builtin_trap();  // wrote what it promises to refuse
    ktx2::Texture back;
    try {
        back = ktx2::decode(file, "roundtrip.ktx2");
    } catch (const InputError&) {
        __builtin_trap();  // the reader refused the writer's own file
    }
    t.keyValues["KTXwriter"] = ktx2::writerName();
    if (back.vkFormat != t.vkFormat || back.width != t.width || back.height != t.height ||
        back.faceCount != t.faceCount || back.levelCount != t.levelCount || back.levels != t.levels ||
        back.keyValues != t.keyValues)
        __builtin_trap();
    const std::size_t cut = size ? (std::size_t(data[0]) * 7919 + size) % file.size() : 0;
    try {
        (void)ktx2::decode(std::span<const std::uint8_t>(file.data(), cut), "truncated.ktx2");
        __builtin_trap();  // a truncated file was accepted
    } catch (const InputError&) {
    }
    return 0;
}

}  // namespace heliograph::fuzz

HELIOGRAPH_FUZZ_ENTRY(ktx2RoundTrip)
