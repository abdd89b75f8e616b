// OpenImageIO reading with every failure turned into a one-line InputError naming the file.
// Internal to formats/image: the public headers never include OpenImageIO.
#pragma once

#include <filesystem>
#include <memory>

#include <OpenImageIO/imageio.h>

namespace heliograph::image::detail {

// Opens an image and reads its header only (no pixels are decoded or allocated yet). Refuses
// orientations that transpose the image (see orientation.h).
std::unique_ptr<OIIO::ImageInput> openImage(const std::filesystem::path& path);

// The file's "Orientation" (1 when absent).
int orientationOf(const OIIO::ImageSpec& spec);

// Reads channels [chbegin, chend) of subimage 0 as float into `dst`, one pixel every `xstride`
// bytes, rows tightly following each other. Refuses a partial read: OIIO may return "success"
// with an error pending for a truncated file, so both the result and has_error() are checked.
void readPixels(OIIO::ImageInput& in, const std::filesystem::path& path, int chbegin, int chend, float* dst,
                OIIO::stride_t xstride);

}  // namespace heliograph::image::detail
