#include "tests/formats/image/image_test_files.h"

#include <fstream>
#include <iterator>
#include <stdexcept>

#include <OpenImageIO/imageio.h>

namespace heliograph::image::test {

void writeHdr(const std::filesystem::path& path, const FloatImage& rgb) {
    auto out = OIIO::ImageOutput::create("hdr");
    if (!out) throw std::runtime_error("no hdr writer");
    OIIO::ImageSpec spec(rgb.width, rgb.height, 3, OIIO::TypeDesc::FLOAT);
    if (!out->open(path.string(), spec) || !out->write_image(OIIO::TypeDesc::FLOAT, rgb.pixels.data()) ||
        !out->close())
        throw std::runtime_error("cannot write " + path.string() + ": " + out->geterror());
}

void writeBytes(const std::filesystem::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string readBytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void truncateFile(const std::filesystem::path& path, double fraction) {
    const auto size = std::filesystem::file_size(path);
    std::filesystem::resize_file(path, static_cast<std::uintmax_t>(static_cast<double>(size) * fraction));
}

std::string garbageBytes(std::size_t count, unsigned seed) {
    std::string bytes(count, '\0');
    unsigned state = seed | 1u;
    for (char& b : bytes) {
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        b = static_cast<char>(state >> 24);
    }
    return bytes;
}

}  // namespace heliograph::image::test
