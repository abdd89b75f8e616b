#include "formats/image/oiio_read.h"

#include <string>

#include "formats/image/orientation.h"
#include "pipeline/core/error.h"

namespace heliograph::image::detail {
namespace {

std::string orUnknown(std::string message) { return message.empty() ? "unknown error" : message; }

}  // namespace

std::unique_ptr<OIIO::ImageInput> openImage(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw InputError(path.string(), "cannot read image: no such file");
    if (!std::filesystem::is_regular_file(path, ec))
        throw InputError(path.string(), "cannot read image: not a regular file");
    // Without this OIIO premultiplies colour by alpha when reading PNG and similar files; we want
    // the values as stored (loadLatLong ignores alpha, and readImage promises the file's values).
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path.string(), &config);
    // OIIO::geterror() also clears the message, so it cannot leak into the next open.
    if (!in) throw InputError(path.string(), "cannot read image: " + orUnknown(OIIO::geterror()));
    const int orientation = orientationOf(in->spec());
    if (!isSupportedOrientation(orientation))
        throw InputError(path.string(), "image orientation " + std::to_string(orientation) +
                                            " (transposed or rotated 90 degrees) is not supported");
    return in;
}

int orientationOf(const OIIO::ImageSpec& spec) { return spec.get_int_attribute("Orientation", 1); }

void readPixels(OIIO::ImageInput& in, const std::filesystem::path& path, int chbegin, int chend, float* dst,
                OIIO::stride_t xstride) {
    const OIIO::ImageSpec& spec = in.spec();
    const OIIO::stride_t ystride = xstride * spec.width;
    bool ok = in.read_image(0, 0, chbegin, chend, OIIO::TypeDesc::FLOAT, dst, xstride, ystride);
    // geterror() clears the pending message; leaving one behind makes OIIO print it at exit.
    std::string error = in.has_error() ? in.geterror() : std::string();
    if (!ok || !error.empty())
        throw InputError(path.string(),
                         "cannot read image pixels (truncated or corrupt): " + orUnknown(error));
}

}  // namespace heliograph::image::detail
