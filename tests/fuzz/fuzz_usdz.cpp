// USDZ packages: the zip index from memory (UsdzPackage::fromBytes, every member's bytes), then
// the package as an in-memory stage through import.
#include "formats/usd/usdz.h"
#include "pipeline/core/error.h"
#include "tests/fuzz/fuzz_stage.h"
#include "tests/fuzz/fuzz_support.h"

namespace heliograph::fuzz {

int usdz(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes = asText(data, size);
    try {
        auto pkg = usd::UsdzPackage::fromBytes(std::string(bytes), "fuzz.usdz");
        std::size_t total = 0;
        for (const auto& m : pkg->members()) {
            std::string_view member = pkg->bytes(m);
            if (!member.empty()) total += static_cast<unsigned char>(member.front()) + static_cast<unsigned char>(member.back());
            if (pkg->find(m.name) == nullptr) __builtin_trap();  // every indexed member can be found again
        }
        (void)total;
    } catch (const InputError&) {
        return 0;
    }
    try {
        const std::string path = memoryPath("fuzz.usdz");
        refineSmallMeshes(importMemoryStage(path, {{path, std::string(bytes)}}));
    } catch (const InputError&) {
    }
    return 0;
}

}  // namespace heliograph::fuzz

HELIOGRAPH_FUZZ_ENTRY(usdz)
