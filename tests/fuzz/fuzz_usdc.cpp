// Binary USD (crate) layers: the file from memory through readCrate, then every value decoded (the
// numeric arrays are lazy, so this is what reaches their decoders), then the layer as the root of
// an in-memory stage through composition and import. Seeded with the shared crate files.
#include "formats/usd/crate.h"
#include "pipeline/core/error.h"
#include "tests/formats/usd/layer_compare.h"
#include "tests/fuzz/fuzz_stage.h"
#include "tests/fuzz/fuzz_support.h"

namespace heliograph::fuzz {

int usdc(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes = asText(data, size);
    try {
        auto layer = usd::readCrate(usd::ownBytes(std::string(bytes)), "fuzz.usdc");
        for (const auto& [path, spec] : layer->specs)
            if (!path.isAbsolute()) __builtin_trap();  // every spec path the reader builds is absolute
        test::resolveAllValues(*layer);
    } catch (const InputError&) {
        return 0;
    }
    try {
        const std::string path = memoryPath("fuzz.usdc");
        refineSmallMeshes(importMemoryStage(path, {{path, std::string(bytes)}}));
    } catch (const InputError&) {
    }
    return 0;
}

}  // namespace heliograph::fuzz

HELIOGRAPH_FUZZ_ENTRY(usdc)
