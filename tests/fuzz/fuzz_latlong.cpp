// The environment loader (loadLatLong reads a path through OpenImageIO): the input becomes a
// scratch .exr when it starts with the OpenEXR magic, else a scratch .hdr. The pixel limit is
// lowered to 4 Mpixel so a valid-but-large header is refused rather than allocated; the limit
// logic itself is the same one the CLI runs with its 2 GiB default.
#include "formats/image/latlong_loader.h"
#include "pipeline/core/error.h"
#include "tests/fuzz/fuzz_support.h"

namespace heliograph::fuzz {

int latlong(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes = asText(data, size);
    const bool exr = bytes.substr(0, 4) == std::string_view("\x76\x2f\x31\x01", 4);
    image::LoadLimits limits;
    limits.maxPixels = 4u << 20;
    try {
        image::LatLongImage im = image::loadLatLong(writeScratch(exr ? "fuzz.exr" : "fuzz.hdr", bytes), limits);
        if (im.image.width != 2 * im.image.height || im.image.channels != 4 ||
            im.image.pixels.size() != static_cast<std::size_t>(im.image.width) * im.image.height * 4)
            __builtin_trap();  // the loader's promise: RGBA, exactly 2:1
    } catch (const InputError&) {
    }
    return 0;
}

}  // namespace heliograph::fuzz

HELIOGRAPH_FUZZ_ENTRY(latlong)
