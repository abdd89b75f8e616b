// The boundary between the heliograph binary and the image module (libheliograph_image.so),
// which alone links OpenImageIO: its dependency tree is ~250 shared libraries (OpenCV, GDAL,
// FFmpeg, OpenVDB, DCMTK...) that cost ~0.4 s at every process start when linked into the
// binary. The binary loads the module on the first image it reads or writes (image_file.h) and
// calls through this table; both sides are built from this header in the same build, and `abi`
// guards against a module from another one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/core/module_call.h"

namespace heliograph::image {

inline constexpr int kImageModuleAbi = 1;

// An image to open: the file at `name`, or (inMemory) `size` bytes held in memory that outlive
// the reader, `name` then only naming it in messages and `extension` picking the decoder.
struct ImageSource {
    std::string name;
    bool inMemory = false;
    const std::uint8_t* bytes = nullptr;
    std::size_t size = 0;
    std::string extension;
    // Colour as stored, not premultiplied by alpha (OpenImageIO's default for PNG and the like).
    bool unassociatedAlpha = true;
};

// What the header says, before any pixel is decoded.
struct ImageHeader {
    int width = 0, height = 0, depth = 1, channels = 0;
    int orientation = 1;                   // TIFF/EXIF code, 1 when absent (orientation.h)
    int tileWidth = 0, tileHeight = 0;     // 0: scanlines
    bool floatingPoint = false;            // half, float or double samples
    bool eightBit = false;                 // unsigned 8-bit samples (sRGB-encoded colour, usually)
};

enum class Encoding { ExrFloat, ExrHalf, Png };

// An image to encode in memory: `pixels` are floats for EXR, bytes for PNG, 1-4 channels
// interleaved, row 0 at the top. `name` for messages.
struct EncodeRequest {
    Encoding encoding = Encoding::Png;
    int width = 0, height = 0, channels = 0;
    const void* pixels = nullptr;
    std::string name;
};

// Text drawn over an RGBA float image in place (plots): `font` a TrueType file.
struct TextRequest {
    float* rgba = nullptr;
    int width = 0, height = 0;
    int x = 0, y = 0;  // the baseline's left end
    std::string text, font;
    int size = 12;
    float colour[4] = {0, 0, 0, 1};
};

struct ImageModule {
    int abi = kImageModuleAbi;
    // Opens the image and reads its header; `reader` is closed with close().
    ModuleError (*open)(const ImageSource& source, void*& reader, ImageHeader& header);
    // Rows [y0, y1) of channels [chbegin, chend) as float, one pixel every `xstride` bytes, rows
    // tightly following each other. For tiled files y0 and y1 are multiples of the tile height
    // (or the image's end). A truncated or corrupt file is an InputError naming it.
    ModuleError (*read)(void* reader, int y0, int y1, int chbegin, int chend, float* dst, std::ptrdiff_t xstride);
    void (*close)(void* reader);
    ModuleError (*encode)(const EncodeRequest& request, std::vector<std::uint8_t>& bytes);
    ModuleError (*renderText)(const TextRequest& request);
};

}  // namespace heliograph::image

// The module's one exported symbol.
extern "C" const heliograph::image::ImageModule* heliograph_image_module();
