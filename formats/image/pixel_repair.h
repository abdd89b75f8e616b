// Scanning HDR pixels for values the bake cannot use. One NaN texel poisons every mip above it
// and every filtered sample that touches it (ibl-methods.md §2.3), so load-time repair is the
// only place it can be stopped cheaply; the counts are reported so a user learns their file is odd.
#pragma once

#include <cstdint>

#include "formats/image/float_image.h"

namespace heliograph::image {

struct PixelRepairs {
    std::uint64_t nan = 0;       // replaced by 0
    std::uint64_t posInf = 0;    // replaced by the largest finite value of its channel
    std::uint64_t negInf = 0;    // replaced by 0
    std::uint64_t negative = 0;  // negative finite values, replaced by 0 (radiance cannot be negative)
    std::uint64_t total() const { return nan + posInf + negInf + negative; }
};

// Repairs channels [0, channelCount) of every pixel in place and counts what it changed; other
// channels (alpha) are left alone. +Inf becomes the channel's largest finite value, not 0,
// because a saturated sun should keep most of its energy rather than turn into a black hole.
PixelRepairs repairPixels(FloatImage& image, int channelCount);

}  // namespace heliograph::image
