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

void truncateFile(const std::filesystem::path& path, double fraction) {
    const auto size = std::filesystem::file_size(path);
    std::filesystem::resize_file(path, static_cast<std::uintmax_t>(static_cast<double>(size) * fraction));
}


}  // namespace heliograph::image::test
