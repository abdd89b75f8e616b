#include "formats/image/image_file.h"

#include <stdexcept>

#include "formats/image/orientation.h"
#include "pipeline/core/error.h"
#include "pipeline/core/module_loader.h"

namespace heliograph::image {

const ImageModule& imageModule() {
    static const ImageModule* m =
        moduleTable<ImageModule>("libheliograph_image.so", "heliograph_image_module", kImageModuleAbi);
    if (!m) throw InputError("libheliograph_image.so", "cannot load module: it is from another build of heliograph");
    return *m;
}

ImageFile::ImageFile(const ImageSource& source) : name_(source.name) {
    rethrow(imageModule().open(source, reader_, header_));
}

ImageFile::ImageFile(ImageFile&& other) noexcept
    : name_(std::move(other.name_)), reader_(other.reader_), header_(other.header_) {
    other.reader_ = nullptr;
}

ImageFile::~ImageFile() {
    if (reader_) imageModule().close(reader_);
}

ImageFile ImageFile::open(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw InputError(path.string(), "cannot read image: no such file");
    if (!std::filesystem::is_regular_file(path, ec))
        throw InputError(path.string(), "cannot read image: not a regular file");
    ImageSource source;
    source.name = path.string();
    ImageFile file(source);
    const int orientation = file.header().orientation;
    if (!isSupportedOrientation(orientation))
        throw InputError(path.string(), "image orientation " + std::to_string(orientation) +
                                            " (transposed or rotated 90 degrees) is not supported");
    return file;
}

ImageFile ImageFile::openBytes(const std::uint8_t* bytes, std::size_t size, const std::string& name,
                               const std::string& extension, bool unassociatedAlpha) {
    return ImageFile(ImageSource{.name = name,
                                 .inMemory = true,
                                 .bytes = bytes,
                                 .size = size,
                                 .extension = extension,
                                 .unassociatedAlpha = unassociatedAlpha});
}

void ImageFile::read(int y0, int y1, int chbegin, int chend, float* dst, std::ptrdiff_t xstride) {
    rethrow(imageModule().read(reader_, y0, y1, chbegin, chend, dst, xstride));
}

}  // namespace heliograph::image
