// The KTX2 reader on the raw bytes: anything may be refused with InputError; what is accepted
// must hold exactly the bytes its header describes.
#include "formats/ktx2/ktx2_reader.h"
#include "formats/ktx2/vk_format.h"
#include "pipeline/core/error.h"
#include "tests/fuzz/fuzz_support.h"

namespace heliograph::fuzz {

int ktx2(const std::uint8_t* data, std::size_t size) {
    try {
        ktx2::Texture t = ktx2::decode(std::span<const std::uint8_t>(data, size), "fuzz.ktx2");
        if (t.levels.size() != t.levelCount || t.width == 0 || t.height == 0) __builtin_trap();
        for (std::uint32_t i = 0; i < t.levelCount; ++i)
            if (t.levels[i].size() != ktx2::levelByteSize(t.vkFormat, t.width, t.height, t.faceCount, i)) __builtin_trap();
    } catch (const InputError&) {
    }
    return 0;
}

}  // namespace heliograph::fuzz

HELIOGRAPH_FUZZ_ENTRY(ktx2)
