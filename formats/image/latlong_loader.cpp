#include "formats/image/latlong_loader.h"

#include <cmath>
#include <cstddef>
#include <cstdint>

#include <fmt/format.h>

#include "formats/image/image_file.h"
#include "formats/image/orientation.h"
#include "pipeline/core/error.h"

namespace heliograph::image {
namespace {

constexpr int kChannels = 4;

float srgbToLinear(float v) { return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f); }

// Everything that can be refused from the header alone, before any pixel memory exists.
void checkHeader(const std::string& file, const ImageHeader& spec, const LoadLimits& limits) {
    if (spec.width <= 0 || spec.height <= 0)
        throw InputError(file, fmt::format("image has zero size ({}x{})", spec.width, spec.height));
    if (spec.depth > 1) throw InputError(file, "volume images cannot be lat-long environments");
    if (spec.channels <= 0) throw InputError(file, "image has no channels");
    checkPixelLimit(file, static_cast<std::uint64_t>(spec.width), static_cast<std::uint64_t>(spec.height),
                    kChannels * sizeof(float), limits);
    if (static_cast<std::int64_t>(spec.width) != 2 * static_cast<std::int64_t>(spec.height))
        throw InputError(
            file, fmt::format("lat-long images must be 2:1, this one is {}x{}", spec.width, spec.height));
}

}  // namespace

LatLongFile openLatLong(const std::filesystem::path& path, const LoadLimits& limits) {
    LatLongFile f{ImageFile::open(path)};
    checkHeader(path.string(), f.in.header(), limits);
    return f;
}

LatLongImage loadLatLong(const std::filesystem::path& path, const LoadLimits& limits) {
    return readLatLong(openLatLong(path, limits));
}

LatLongImage readLatLong(LatLongFile&& f) {
    ImageFile in = std::move(f.in);
    const std::string file = in.name();
    const ImageHeader& spec = in.header();

    // Grey (and grey + alpha) read one channel; everything else its first three. Reading straight
    // into the RGBA buffer with a pixel stride avoids a second full-size copy.
    const int colourChannels = spec.channels >= 3 ? 3 : 1;
    LatLongImage result;
    result.path = file;
    FloatImage& image = result.image;
    image.width = spec.width;
    image.height = spec.height;
    image.channels = kChannels;
    image.pixels.assign(
        static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height) * kChannels, 1.0f);
    in.readAll(0, colourChannels, image.pixels.data(), std::ptrdiff_t(kChannels * sizeof(float)));
    const int orientation = spec.orientation;
    const bool srgb = colourChannels == 3 && spec.eightBit;
    if (srgb)
        for (std::size_t i = 0; i < image.pixels.size(); i += kChannels)
            for (int c = 0; c < 3; ++c) image.pixels[i + c] = srgbToLinear(image.pixels[i + c]);
    reorientToNormal(image, orientation);

    // Repair before replicating grey, so each float of the file is counted once.
    result.repairs = repairPixels(image, colourChannels);
    if (colourChannels == 1) {
        for (std::size_t i = 0; i < image.pixels.size(); i += kChannels)
            image.pixels[i + 1] = image.pixels[i + 2] = image.pixels[i];
    }
    return result;
}

}  // namespace heliograph::image
