// The environment's thumbnail for the review page: the radiance lat-long, box-filtered to a small
// 2:1 image, exposed so its geometric-mean luminance sits at middle grey (HDRs differ by orders of
// magnitude: a studio's softboxes, a 50 000 sun), tone-mapped with Khronos PBR Neutral, sRGB.
#pragma once

#include <cstdint>
#include <vector>

#include "formats/image/float_image.h"

namespace heliograph::publish {

// PNG bytes, width x width / 2.
std::vector<std::uint8_t> environmentThumbnail(const image::FloatImage& latlong, int width = 256);

}  // namespace heliograph::publish
