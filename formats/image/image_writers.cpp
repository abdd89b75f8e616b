#include "formats/image/image_writers.h"

#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>

#include "formats/image/image_file.h"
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

std::vector<std::uint8_t> encode(Encoding encoding, const std::string& name, int width, int height, int channels,
                                 const void* pixels) {
    std::vector<std::uint8_t> bytes;
    rethrow(imageModule().encode({encoding, width, height, channels, pixels, name}, bytes));
    return bytes;
}

void write(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes) {
    writeFileAtomic(path, std::span<const std::uint8_t>(bytes.data(), bytes.size()));
}

}  // namespace

void writeExr(const std::filesystem::path& path, const FloatImage& image) {
    checkShape(path, image.width, image.height, image.channels, image.pixels.size());
    write(path, encode(Encoding::ExrFloat, path.string(), image.width, image.height, image.channels,
                       image.pixels.data()));
}

std::vector<std::uint8_t> encodeExr(const FloatImage& image, bool half) {
    checkShape("(memory)", image.width, image.height, image.channels, image.pixels.size());
    return encode(half ? Encoding::ExrHalf : Encoding::ExrFloat, "memory.exr", image.width, image.height,
                  image.channels, image.pixels.data());
}

void writePng(const std::filesystem::path& path, const std::vector<std::uint8_t>& rgba8, int width,
              int height, int channels) {
    checkShape(path, width, height, channels, rgba8.size());
    write(path, encode(Encoding::Png, path.string(), width, height, channels, rgba8.data()));
}

std::vector<std::uint8_t> encodePng(const std::vector<std::uint8_t>& rgba8, int width, int height, int channels) {
    checkShape("(memory)", width, height, channels, rgba8.size());
    return encode(Encoding::Png, "memory.png", width, height, channels, rgba8.data());
}

}  // namespace heliograph::image
