// Loading an equirectangular (lat-long) environment: Radiance .hdr, OpenEXR, or anything else
// OpenImageIO reads. The result is always RGBA float with alpha 1, its bad values repaired.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "formats/image/float_image.h"
#include "formats/image/image_file.h"
#include "formats/image/load_limits.h"
#include "formats/image/pixel_repair.h"

namespace heliograph::image {

struct LatLongImage {
    FloatImage image;      // RGBA, 4 channels, alpha = 1; width == 2 * height
    PixelRepairs repairs;  // what was replaced, per float of the colour channels read
    std::string path;      // the file it came from, for messages and reports
};

// path:   the image file.
// limits: largest image accepted, checked against the header before pixels are allocated.
// Throws InputError (one line, naming the file) for an unreadable, corrupt or truncated file, a
// zero-sized or oversized image, or one that is not exactly 2:1. One channel is grey (copied to
// RGB), two are grey + alpha, three or more give RGB; any alpha in the file is ignored. An 8-bit
// colour image (PNG, JPEG) holds sRGB-encoded values and is decoded to linear, as Storm's
// HioImage reads a DomeLight's 8-bit texture; float and 16-bit files are taken as linear.
LatLongImage loadLatLong(const std::filesystem::path& path, const LoadLimits& limits = {});

// The same in two steps, so that a caller can refuse a file before starting other work and
// decode its pixels beside that work: openLatLong makes every check the header allows (all of
// loadLatLong's refusals but a truncated or corrupt pixel stream), readLatLong the rest.
struct LatLongFile {
    ImageFile in;
};
LatLongFile openLatLong(const std::filesystem::path& path, const LoadLimits& limits = {});
LatLongImage readLatLong(LatLongFile&& file);

// readLatLong reduced by `factor` (a power of two dividing width and height) on the way in: the
// file is read in bands and each f x f block becomes one pixel, the block's rows weighted by their
// solid angle so it keeps their power (reference::downsample's rule). Repairs and their counts are
// readLatLong's, applied before the filter. The full-resolution image is never held, so a 16k
// source costs its reduced size in memory. factor 1 is readLatLong.
LatLongImage readLatLongReduced(LatLongFile&& file, std::uint32_t factor);
// The largest power of two that divides both the width and the height.
std::uint32_t latLongReductionLimit(const ImageHeader& header);

}  // namespace heliograph::image
