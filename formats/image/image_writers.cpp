#include "formats/image/image_writers.h"

#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "pipeline/core/atomic_file.h"

namespace heliograph::image {
namespace {

void checkShape(const std::filesystem::path& path, int width, int height, int channels, std::size_t values) {
    if (width <= 0 || height <= 0 || channels < 1 || channels > 4)
        throw std::invalid_argument("cannot write " + path.string() + ": bad image shape " +
                                    std::to_string(width) + "x" + std::to_string(height) + "x" +
                                    std::to_string(channels));
    if (values != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
                      static_cast<std::size_t>(channels))
        throw std::invalid_argument("cannot write " + path.string() + ": pixel buffer size does not match " +
                                    std::to_string(width) + "x" + std::to_string(height) + "x" +
                                    std::to_string(channels));
}

// Encodes with the named OIIO plugin into memory. The format is chosen by name, not by the path's
// extension, so a ".tmp" or extension-less path still works.
std::vector<unsigned char> encode(const std::filesystem::path& path, const char* formatName,
                                  const OIIO::ImageSpec& spec, const void* pixels, OIIO::TypeDesc pixelType) {
    const std::string file = path.string();
    auto out = OIIO::ImageOutput::create(formatName);
    if (!out)
        throw std::runtime_error("cannot write " + file + ": OpenImageIO has no " + formatName + " writer");
    if (!out->supports("ioproxy"))
        throw std::runtime_error("cannot write " + file + ": the " + std::string(formatName) +
                                 " writer cannot encode to memory");
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput memory(bytes);
    bool ok = out->set_ioproxy(&memory) && out->open(file, spec) && out->write_image(pixelType, pixels) &&
              out->close();
    std::string error = out->has_error() ? out->geterror() : std::string();
    if (!ok || !error.empty())
        throw std::runtime_error("cannot write " + file + ": " + (error.empty() ? "unknown error" : error));
    return bytes;
}

// ... then writes the bytes atomically.
void encodeAndWrite(const std::filesystem::path& path, const char* formatName, const OIIO::ImageSpec& spec,
                    const void* pixels) {
    std::vector<unsigned char> bytes = encode(path, formatName, spec, pixels, spec.format);
    writeFileAtomic(path, std::span<const std::uint8_t>(bytes.data(), bytes.size()));
}

OIIO::ImageSpec exrSpec(const FloatImage& image, OIIO::TypeDesc type) {
    OIIO::ImageSpec spec(image.width, image.height, image.channels, type);
    if (image.channels == 1) spec.channelnames = {"Y"};
    spec.attribute("compression", "zip");
    // OpenImageIO stamps EXRs with the write time unless DateTime is given; a fixed (empty) value
    // keeps identical images byte-identical, which content-addressed caching relies on.
    spec.attribute("DateTime", "");
    return spec;
}

}  // namespace

void writeExr(const std::filesystem::path& path, const FloatImage& image) {
    checkShape(path, image.width, image.height, image.channels, image.pixels.size());
    encodeAndWrite(path, "openexr", exrSpec(image, OIIO::TypeDesc::FLOAT), image.pixels.data());
}

std::vector<std::uint8_t> encodeExr(const FloatImage& image, bool half) {
    checkShape("(memory)", image.width, image.height, image.channels, image.pixels.size());
    OIIO::ImageSpec spec = exrSpec(image, half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT);
    auto bytes = encode("memory.exr", "openexr", spec, image.pixels.data(), OIIO::TypeDesc::FLOAT);
    return {bytes.begin(), bytes.end()};
}

namespace {
OIIO::ImageSpec pngSpec(int width, int height, int channels) {
    OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
    // The bytes are what the file should hold (PNG alpha is straight). Without this OIIO assumes
    // premultiplied input and divides colour by alpha on the way out.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    // zlib level 4 with the Sub filter on every row: a 1024^2 turntable frame in 27 ms instead of
    // 84 (level 6 with adaptive filtering, OIIO's default) at the same size (116 KB); frames are
    // encoded while the next renders, on a machine whose cores the rasteriser also wants.
    spec.attribute("png:compressionLevel", 4);
    spec.attribute("png:filter", 16);  // PNG_FILTER_SUB
    if (channels == 2) {
        spec.channelnames = {"Y", "A"};
        spec.alpha_channel = 1;
    }
    return spec;
}
}  // namespace

void writePng(const std::filesystem::path& path, const std::vector<std::uint8_t>& rgba8, int width,
              int height, int channels) {
    checkShape(path, width, height, channels, rgba8.size());
    encodeAndWrite(path, "png", pngSpec(width, height, channels), rgba8.data());
}

std::vector<std::uint8_t> encodePng(const std::vector<std::uint8_t>& rgba8, int width, int height, int channels) {
    checkShape("(memory)", width, height, channels, rgba8.size());
    auto bytes = encode("memory.png", "png", pngSpec(width, height, channels), rgba8.data(), OIIO::TypeDesc::UINT8);
    return {bytes.begin(), bytes.end()};
}

}  // namespace heliograph::image
