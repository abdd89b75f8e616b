#include "formats/image/image_reader.h"

#include <cstddef>

#include "formats/image/image_file.h"
#include "formats/image/orientation.h"
#include "pipeline/core/error.h"

namespace heliograph::image {
namespace {

// Every channel of `file`, row 0 = top.
FloatImage readWhole(ImageFile& file, const LoadLimits& limits) {
    const ImageHeader& h = file.header();
    if (h.width <= 0 || h.height <= 0 || h.channels <= 0) throw InputError(file.name(), "image has no pixels");
    if (h.depth > 1) throw InputError(file.name(), "volume images are not supported");
    checkPixelLimit(file.name(), std::uint64_t(h.width), std::uint64_t(h.height),
                    sizeof(float) * std::uint64_t(h.channels), limits);
    FloatImage image;
    image.width = h.width;
    image.height = h.height;
    image.channels = h.channels;
    image.pixels.resize(std::size_t(h.width) * std::size_t(h.height) * std::size_t(h.channels));
    file.readAll(0, h.channels, image.pixels.data(), std::ptrdiff_t(sizeof(float)) * h.channels);
    reorientToNormal(image, h.orientation);
    return image;
}

}  // namespace

FloatImage readImage(const std::filesystem::path& path, const LoadLimits& limits) {
    ImageFile file = ImageFile::open(path);
    return readWhole(file, limits);
}

FloatImage readImageBytes(const std::vector<std::uint8_t>& bytes, const std::string& name,
                          const std::string& extension, const LoadLimits& limits) {
    const std::string ext = extension.empty() ? std::filesystem::path(name).extension().string() : extension;
    ImageFile file = ImageFile::openBytes(bytes.data(), bytes.size(), name, ext);
    return readWhole(file, limits);
}

}  // namespace heliograph::image
