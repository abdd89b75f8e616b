// Reading through OpenImageIO with every failure turned into a one-line InputError naming the
// image. OIIO may return "success" with an error pending for a truncated file, so both the
// result and has_error() are checked; geterror() clears the message, which otherwise leaks into
// the next call or is printed at exit.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <memory>
#include <string>

#include "formats/image/oiio_module.h"
#include "pipeline/core/error.h"

namespace heliograph::image::oiio {
namespace {

std::string orUnknown(std::string message) { return message.empty() ? "unknown error" : message; }

struct Reader {
    std::string name;
    std::unique_ptr<OIIO::Filesystem::IOMemReader> memory;  // an image in memory, read in place
    std::unique_ptr<OIIO::ImageInput> in;
};

std::unique_ptr<OIIO::ImageInput> openInMemory(const ImageSource& source, Reader& r) {
    r.memory = std::make_unique<OIIO::Filesystem::IOMemReader>(const_cast<std::uint8_t*>(source.bytes), source.size);
    const std::string name = "memory" + source.extension;
    if (!source.unassociatedAlpha) return OIIO::ImageInput::open(name, nullptr, r.memory.get());
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    // With a config, OIIO 2.4 takes the proxy from this attribute only (the argument alone
    // leaves it opening a file named "memory.png").
    void* proxy = r.memory.get();
    config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    return OIIO::ImageInput::open(name, &config, r.memory.get());
}

}  // namespace

void* open(const ImageSource& source, ImageHeader& header) {
    auto r = std::make_unique<Reader>();
    r->name = source.name;
    if (source.inMemory) {
        r->in = openInMemory(source, *r);
        if (!r->in) throw InputError(source.name, "cannot decode image: " + orUnknown(OIIO::geterror()));
    } else {
        OIIO::ImageSpec config;
        if (source.unassociatedAlpha) config.attribute("oiio:UnassociatedAlpha", 1);
        r->in = OIIO::ImageInput::open(source.name, &config);
        if (!r->in) throw InputError(source.name, "cannot read image: " + orUnknown(OIIO::geterror()));
    }
    const OIIO::ImageSpec& spec = r->in->spec();
    header.width = spec.width, header.height = spec.height, header.depth = spec.depth;
    header.channels = spec.nchannels;
    header.orientation = spec.get_int_attribute("Orientation", 1);
    header.tileWidth = spec.tile_width, header.tileHeight = spec.tile_height;
    header.floatingPoint = spec.format.is_floating_point();
    header.eightBit = spec.format == OIIO::TypeDesc::UINT8;
    return r.release();
}

void read(void* reader, int y0, int y1, int chbegin, int chend, float* dst, std::ptrdiff_t xstride) {
    Reader& r = *static_cast<Reader*>(reader);
    OIIO::ImageInput& in = *r.in;
    const OIIO::ImageSpec& spec = in.spec();
    const OIIO::stride_t ystride = xstride * spec.width;
    const int ys = spec.y + y0, ye = spec.y + y1;
    bool ok;
    if (y0 == 0 && y1 == spec.height)
        ok = in.read_image(0, 0, chbegin, chend, OIIO::TypeDesc::FLOAT, dst, xstride, ystride);
    else if (spec.tile_width > 0)
        ok = in.read_tiles(0, 0, spec.x, spec.x + spec.width, ys, ye, spec.z, spec.z + 1, chbegin, chend,
                           OIIO::TypeDesc::FLOAT, dst, xstride, ystride);
    else
        ok = in.read_scanlines(0, 0, ys, ye, spec.z, chbegin, chend, OIIO::TypeDesc::FLOAT, dst, xstride, ystride);
    std::string error = in.has_error() ? in.geterror() : std::string();
    if (!ok || !error.empty())
        throw InputError(r.name, "cannot read image pixels (truncated or corrupt): " + orUnknown(error));
}

void close(void* reader) { delete static_cast<Reader*>(reader); }

}  // namespace heliograph::image::oiio
