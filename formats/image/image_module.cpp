// The image module's entry point: OpenImageIO behind a table of functions that catch every
// exception (module_call.h).
#include "formats/image/image_module.h"

#include "formats/image/oiio_module.h"

namespace heliograph::image {
namespace {

ModuleError open(const ImageSource& source, void*& reader, ImageHeader& header) {
    return guarded([&] { reader = oiio::open(source, header); });
}

ModuleError read(void* reader, int y0, int y1, int chbegin, int chend, float* dst, std::ptrdiff_t xstride) {
    return guarded([&] { oiio::read(reader, y0, y1, chbegin, chend, dst, xstride); });
}

ModuleError encode(const EncodeRequest& request, std::vector<std::uint8_t>& bytes) {
    return guarded([&] { bytes = oiio::encode(request); });
}

ModuleError renderText(const TextRequest& request) {
    return guarded([&] { oiio::renderText(request); });
}

}  // namespace
}  // namespace heliograph::image

extern "C" __attribute__((visibility("default"))) const heliograph::image::ImageModule* heliograph_image_module() {
    using namespace heliograph::image;
    static const ImageModule table{kImageModuleAbi, open, read, oiio::close, encode, renderText};
    return &table;
}
