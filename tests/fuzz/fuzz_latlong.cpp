// The environment loader (loadLatLong reads a path through OpenImageIO): the input becomes a
// scratch .exr when it starts with the OpenEXR magic, else a scratch .hdr. The pixel limit is
// lowered to 4 Mpixel so a valid-but-large header is refused rather than allocated; the limit
// logic itself is the same one the CLI runs with its 2 GiB default.
#include "formats/image/latlong_loader.h"
#include "pipeline/core/error.h"
#include "tests/fuzz/fuzz_support.h"

#include <OpenImageIO/imageio.h>

namespace heliograph::fuzz {

int latlong(const std::uint8_t* data, std::size_t size) {
    // One thread: OpenImageIO's and OpenEXR's pools cost more than a tiny image takes to decode.
    // No fallback readers: when the .hdr/.exr reader refuses a mutated file, OpenImageIO would try
    // every other format (LibRaw alone costs ~25 ms an attempt); those readers are Debian's
    // uninstrumented code, invisible to the fuzzer's coverage and to ASan, so trying them only
    // slows the search through our own wrapper (~40 -> several hundred execs/s).
    static const bool once = [] {
        OIIO::attribute("threads", 1);
        OIIO::attribute("exr_threads", 1);
        OIIO::attribute("try_all_readers", 0);
        return true;
    }();
    (void)once;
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
