#include "stages/render/texture_decode.h"

#include <fmt/format.h>
#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>

#include "formats/image/image_file.h"
#include "pipeline/core/error.h"

namespace heliograph::render {

namespace {

std::string extensionFor(const scene::TextureRef& ref) {
    if (ref.mimeType == "image/png") return ".png";
    if (ref.mimeType == "image/jpeg") return ".jpg";
    if (ref.mimeType == "image/webp") return ".webp";
    if (ref.mimeType == "image/x-exr") return ".exr";  // e.g. a texture formats/colour converted
    std::string p = ref.path;
    if (auto b = p.rfind(']'); b != std::string::npos && b + 1 == p.size()) p.pop_back();  // "pkg.usdz[a/b.png]"
    auto dot = p.rfind('.');
    return dot == std::string::npos ? ".png" : p.substr(dot);
}

std::string nameOf(const scene::TextureRef& ref) {
    return ref.path.empty() ? "embedded" + extensionFor(ref) : ref.path;
}

// The image, opened with its header read. Files are read with alpha as stored (OpenImageIO
// would premultiply colour by it); embedded images as OpenImageIO reads them by default, and
// without their orientation applied.
struct OpenedImage {
    image::ImageFile in;
    int orientation = 1;
};

OpenedImage openTexture(const scene::TextureRef& ref) {
    if (!ref.bytes.empty())
        return {image::ImageFile::openBytes(ref.bytes.data(), ref.bytes.size(), nameOf(ref), extensionFor(ref),
                                            false),
                1};
    image::ImageFile in = image::ImageFile::open(ref.path);
    const int orientation = in.header().orientation;
    return {std::move(in), orientation};
}

float srgbToLinear(float v) { return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f); }
float linearToSrgb(float v) { return v <= 0.0031308f ? v * 12.92f : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f; }
std::uint8_t quantize(float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

// Reads rows [y0, y1) of every channel kept as float, `ch` a pixel.
void readRows(image::ImageFile& in, int y0, int y1, int ch, std::vector<float>& rows) {
    rows.resize(std::size_t(y1 - y0) * in.header().width * ch);
    in.read(y0, y1, 0, ch, rows.data(), std::ptrdiff_t(sizeof(float)) * ch);
}

std::uint16_t half(float v) { return static_cast<std::uint16_t>(glm::packHalf1x16(std::isfinite(v) ? v : 0.0f)); }

// Output texel `i` from the float channels `p` of a source pixel (or box average): quantised
// to RGBA8, or kept as half floats for float images.
void store(const float* p, int ch, DecodedImage& d, std::size_t i) {
    const float r = p[0], g = ch <= 2 ? p[0] : p[1], b = ch <= 2 ? p[0] : p[2];
    const float a = ch == 2 ? p[1] : ch == 4 ? p[3] : 1.0f;
    if (!d.rgba16f.empty()) {
        std::uint16_t* o = &d.rgba16f[i * 4];
        o[0] = half(r), o[1] = half(g), o[2] = half(b), o[3] = half(a);
    } else {
        std::uint8_t* o = &d.rgba8[i * 4];
        o[0] = quantize(r), o[1] = quantize(g), o[2] = quantize(b), o[3] = quantize(a);
    }
}

// Box averages of `factor` x `factor` source pixels of one band into output row `oy`; colour
// channels of sRGB images are averaged in linear light (alpha and grey-alpha's alpha never).
void reduceBand(const float* rows, int bandRows, int width, int ch, int factor, bool srgb, DecodedImage& d,
                std::uint32_t oy) {
    std::vector<float> sum(std::size_t(d.width) * ch, 0.0f);
    std::vector<int> count(d.width, 0);
    const int colour = ch == 2 || ch == 4 ? ch - 1 : ch;
    for (int y = 0; y < bandRows; ++y)
        for (int x = 0; x < width; ++x) {
            const float* p = &rows[(std::size_t(y) * width + x) * ch];
            float* s = &sum[std::size_t(x / factor) * ch];
            for (int c = 0; c < ch; ++c) s[c] += srgb && c < colour ? srgbToLinear(p[c]) : p[c];
            ++count[x / factor];
        }
    for (std::uint32_t ox = 0; ox < d.width; ++ox) {
        float* s = &sum[std::size_t(ox) * ch];
        for (int c = 0; c < ch; ++c) {
            s[c] /= float(count[ox]);
            if (srgb && c < colour) s[c] = linearToSrgb(s[c]);
        }
        store(s, ch, d, std::size_t(oy) * d.width + ox);
    }
}

// EXIF/TIFF orientations 2..4 (mirror, 180 degrees, flip) applied to the decoded texels.
template <typename T>
void reorient(std::vector<T>& texels, std::uint32_t width, std::uint32_t height, int orientation) {
    auto texel = [&](std::uint32_t x, std::uint32_t y) { return &texels[(std::size_t(y) * width + x) * 4]; };
    const bool mirrorX = orientation == 2 || orientation == 3, mirrorY = orientation == 3 || orientation == 4;
    if (mirrorY)
        for (std::uint32_t y = 0; y < height / 2; ++y)
            std::swap_ranges(texel(0, y), texel(0, y) + std::size_t(width) * 4, texel(0, height - 1 - y));
    if (mirrorX)
        for (std::uint32_t y = 0; y < height; ++y)
            for (std::uint32_t x = 0; x < width / 2; ++x)
                std::swap_ranges(texel(x, y), texel(x, y) + 4, texel(width - 1 - x, y));
}

}  // namespace

DecodedImage decodeTexture(const scene::TextureRef& ref, std::uint32_t maxSide) {
    OpenedImage image = openTexture(ref);
    const image::ImageHeader& spec = image.in.header();
    const std::string name = nameOf(ref);
    if (spec.width <= 0 || spec.height <= 0 || spec.channels <= 0) throw InputError(name, "image has no pixels");
    if (std::uint64_t(spec.width) * std::uint64_t(spec.height) > kMaxTextureSourcePixels)
        throw InputError(name, fmt::format("image of {}x{} is larger than a texture can be ({} pixels)", spec.width,
                                           spec.height, kMaxTextureSourcePixels));
    const int ch = std::min(spec.channels, 4);
    const int factor = int((std::uint32_t(std::max(spec.width, spec.height)) + maxSide - 1) / std::max(1u, maxSide));
    DecodedImage d;
    d.sourceWidth = std::uint32_t(spec.width), d.sourceHeight = std::uint32_t(spec.height);
    d.width = std::uint32_t((spec.width + factor - 1) / factor);
    d.height = std::uint32_t((spec.height + factor - 1) / factor);
    if (spec.floatingPoint) d.rgba16f.resize(std::size_t(d.width) * d.height * 4);
    else d.rgba8.resize(std::size_t(d.width) * d.height * 4);
    // Bands of whole boxes, and of whole tiles for tiled files; a few MiB of floats at most.
    const int tile = spec.tileWidth > 0 ? std::max(1, spec.tileHeight) : 1;
    const int band = std::lcm(factor, tile) * std::max(1, 64 / std::lcm(factor, tile));
    std::vector<float> rows;
    for (int y0 = 0; y0 < spec.height; y0 += band) {
        const int y1 = std::min(spec.height, y0 + band);
        readRows(image.in, y0, y1, ch, rows);
        for (int b = y0; b < y1; b += factor) {
            const int bandRows = std::min(factor, y1 - b);
            const float* box = rows.data() + std::size_t(b - y0) * spec.width * ch;
            if (factor == 1) {
                for (int x = 0; x < spec.width; ++x)
                    store(box + std::size_t(x) * ch, ch, d, std::size_t(b) * d.width + x);
            } else {
                reduceBand(box, bandRows, spec.width, ch, factor, ref.srgb, d, std::uint32_t(b / factor));
            }
        }
    }
    reorient(d.rgba8, d.width, d.height, image.orientation);
    reorient(d.rgba16f, d.width, d.height, image.orientation);
    return d;
}

}  // namespace heliograph::render
