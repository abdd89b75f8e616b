// Encoding EXR and PNG into memory, and drawing text, through OpenImageIO.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <stdexcept>
#include <string>

#include "formats/image/oiio_module.h"

namespace heliograph::image::oiio {
namespace {

OIIO::ImageSpec exrSpec(const EncodeRequest& r, OIIO::TypeDesc type) {
    OIIO::ImageSpec spec(r.width, r.height, r.channels, type);
    if (r.channels == 1) spec.channelnames = {"Y"};
    spec.attribute("compression", "zip");
    // OpenImageIO stamps EXRs with the write time unless DateTime is given; a fixed (empty) value
    // keeps identical images byte-identical, which content-addressed caching relies on.
    spec.attribute("DateTime", "");
    return spec;
}

OIIO::ImageSpec pngSpec(const EncodeRequest& r) {
    OIIO::ImageSpec spec(r.width, r.height, r.channels, OIIO::TypeDesc::UINT8);
    // The bytes are what the file should hold (PNG alpha is straight). Without this OIIO assumes
    // premultiplied input and divides colour by alpha on the way out.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    // zlib level 4 with the Sub filter on every row: a 1024^2 turntable frame in 27 ms instead of
    // 84 (level 6 with adaptive filtering, OIIO's default) at the same size (116 KB); frames are
    // encoded while the next renders, on a machine whose cores the rasteriser also wants.
    spec.attribute("png:compressionLevel", 4);
    spec.attribute("png:filter", 16);  // PNG_FILTER_SUB
    if (r.channels == 2) {
        spec.channelnames = {"Y", "A"};
        spec.alpha_channel = 1;
    }
    return spec;
}

}  // namespace

// The format is chosen by name, not by an extension, so any destination name works.
std::vector<std::uint8_t> encode(const EncodeRequest& r) {
    const bool png = r.encoding == Encoding::Png;
    const char* formatName = png ? "png" : "openexr";
    const OIIO::ImageSpec spec =
        png ? pngSpec(r) : exrSpec(r, r.encoding == Encoding::ExrHalf ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT);
    auto out = OIIO::ImageOutput::create(formatName);
    if (!out) throw std::runtime_error("cannot write " + r.name + ": OpenImageIO has no " + formatName + " writer");
    if (!out->supports("ioproxy"))
        throw std::runtime_error("cannot write " + r.name + ": the " + std::string(formatName) +
                                 " writer cannot encode to memory");
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput memory(bytes);
    const OIIO::TypeDesc pixelType = png ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT;
    bool ok = out->set_ioproxy(&memory) && out->open(r.name, spec) && out->write_image(pixelType, r.pixels) &&
              out->close();
    std::string error = out->has_error() ? out->geterror() : std::string();
    if (!ok || !error.empty())
        throw std::runtime_error("cannot write " + r.name + ": " + (error.empty() ? "unknown error" : error));
    return {bytes.begin(), bytes.end()};
}

void renderText(const TextRequest& r) {
    // An ImageBuf over the caller's pixels: drawn in place, nothing copied.
    OIIO::ImageBuf b(OIIO::ImageSpec(r.width, r.height, 4, OIIO::TypeDesc::FLOAT), r.rgba);
    const float c[4] = {r.colour[0], r.colour[1], r.colour[2], r.colour[3]};
    if (!OIIO::ImageBufAlgo::render_text(b, r.x, r.y, r.text, r.size, r.font, c))
        throw std::runtime_error("cannot draw text with " + r.font + ": " + b.geterror());
}

}  // namespace heliograph::image::oiio
