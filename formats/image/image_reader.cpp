#include "formats/image/image_reader.h"

#include <cstddef>

#include <OpenImageIO/filesystem.h>

#include "formats/image/oiio_read.h"
#include "formats/image/orientation.h"
#include "pipeline/core/error.h"

namespace heliograph::image {

FloatImage readImage(const std::filesystem::path& path, const LoadLimits& limits) {
    auto in = detail::openImage(path);
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        throw InputError(path.string(), "image has no pixels");
    if (spec.depth > 1) throw InputError(path.string(), "volume images are not supported");
    checkPixelLimit(path.string(), static_cast<std::uint64_t>(spec.width),
                    static_cast<std::uint64_t>(spec.height),
                    sizeof(float) * static_cast<std::uint64_t>(spec.nchannels), limits);

    FloatImage image;
    image.width = spec.width;
    image.height = spec.height;
    image.channels = spec.nchannels;
    image.pixels.resize(static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height) *
                        static_cast<std::size_t>(spec.nchannels));
    detail::readPixels(*in, path, 0, spec.nchannels, image.pixels.data(),
                       static_cast<OIIO::stride_t>(sizeof(float)) * spec.nchannels);
    reorientToNormal(image, detail::orientationOf(spec));
    return image;
}

FloatImage readImageBytes(const std::vector<std::uint8_t>& bytes, const std::string& name,
                          const std::string& extension, const LoadLimits& limits) {
    OIIO::Filesystem::IOMemReader memory(const_cast<std::uint8_t*>(bytes.data()), bytes.size());
    const std::string ext = extension.empty() ? std::filesystem::path(name).extension().string() : extension;
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    // With a config, OIIO 2.4 takes the proxy from this attribute only (the argument alone
    // leaves it opening a file named "memory.png").
    void* proxy = &memory;
    config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    auto in = OIIO::ImageInput::open("memory" + ext, &config, &memory);
    if (!in) throw InputError(name, "cannot decode image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) throw InputError(name, "image has no pixels");
    checkPixelLimit(name, std::uint64_t(spec.width), std::uint64_t(spec.height),
                    sizeof(float) * std::uint64_t(spec.nchannels), limits);
    FloatImage image;
    image.width = spec.width;
    image.height = spec.height;
    image.channels = spec.nchannels;
    image.pixels.resize(std::size_t(spec.width) * std::size_t(spec.height) * std::size_t(spec.nchannels));
    detail::readPixels(*in, name, 0, spec.nchannels, image.pixels.data(),
                       static_cast<OIIO::stride_t>(sizeof(float)) * spec.nchannels);
    reorientToNormal(image, detail::orientationOf(spec));
    return image;
}

}  // namespace heliograph::image
