// An image being read, from the heliograph binary: the OpenImageIO reader lives in the image
// module (image_module.h), loaded on the first image a process opens, so commands that read
// and write no image (--help, plan, a run whose outputs are all cached) never load OpenImageIO.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "formats/image/image_module.h"

namespace heliograph::image {

// The module's table; InputError naming the module when it cannot be loaded.
const ImageModule& imageModule();

class ImageFile {
public:
    // A file. InputError naming it when it does not exist, is not a regular file, cannot be
    // opened, or declares an orientation that transposes it (orientation.h).
    static ImageFile open(const std::filesystem::path& path);
    // `size` bytes that outlive the ImageFile; `name` for messages, `extension` (".png") picks the
    // decoder. Orientation is reported, not checked.
    static ImageFile openBytes(const std::uint8_t* bytes, std::size_t size, const std::string& name,
                               const std::string& extension, bool unassociatedAlpha = true);

    ImageFile(ImageFile&& other) noexcept;
    ImageFile& operator=(ImageFile&&) = delete;
    ~ImageFile();

    const ImageHeader& header() const { return header_; }
    const std::string& name() const { return name_; }
    // Rows [y0, y1) of channels [chbegin, chend) as float, a pixel every `xstride` bytes (see
    // ImageModule::read). InputError naming the image for a truncated or corrupt file.
    void read(int y0, int y1, int chbegin, int chend, float* dst, std::ptrdiff_t xstride);
    // The whole image, as read(0, height, ...).
    void readAll(int chbegin, int chend, float* dst, std::ptrdiff_t xstride) {
        read(0, header_.height, chbegin, chend, dst, xstride);
    }

private:
    explicit ImageFile(const ImageSource& source);
    std::string name_;
    void* reader_ = nullptr;
    ImageHeader header_;
};

}  // namespace heliograph::image
