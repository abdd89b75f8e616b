// Inside the image module only (image_module.h): the OpenImageIO code behind its table. Each
// function may throw (InputError naming the image, std::runtime_error); the table catches.
#pragma once

#include "formats/image/image_module.h"

namespace heliograph::image::oiio {

void* open(const ImageSource& source, ImageHeader& header);
void read(void* reader, int y0, int y1, int chbegin, int chend, float* dst, std::ptrdiff_t xstride);
void close(void* reader);
std::vector<std::uint8_t> encode(const EncodeRequest& request);
void renderText(const TextRequest& request);

}  // namespace heliograph::image::oiio
