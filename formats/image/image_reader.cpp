#include "formats/image/image_reader.h"

#include <cstddef>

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

}  // namespace heliograph::image
