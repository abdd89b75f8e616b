#include "formats/image/pixel_repair.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace heliograph::image {

PixelRepairs repairPixels(FloatImage& image, int channelCount) {
    const auto stride = static_cast<std::size_t>(image.channels);
    const auto count = static_cast<std::size_t>(std::clamp(channelCount, 0, image.channels));
    const std::size_t pixelCount = stride == 0 ? 0 : image.pixels.size() / stride;

    // First pass: the largest finite value per channel, the replacement for +Inf. Starting at 0
    // means a channel with no positive finite value repairs +Inf to 0, like the negatives.
    std::vector<float> maxFinite(count, 0.0f);
    for (std::size_t p = 0; p < pixelCount; ++p) {
        const float* px = &image.pixels[p * stride];
        for (std::size_t c = 0; c < count; ++c)
            if (std::isfinite(px[c])) maxFinite[c] = std::max(maxFinite[c], px[c]);
    }

    PixelRepairs repairs;
    for (std::size_t p = 0; p < pixelCount; ++p) {
        float* px = &image.pixels[p * stride];
        for (std::size_t c = 0; c < count; ++c) {
            float& v = px[c];
            if (std::isnan(v)) {
                v = 0.0f;
                ++repairs.nan;
            } else if (std::isinf(v)) {
                if (v > 0) {
                    v = maxFinite[c];
                    ++repairs.posInf;
                } else {
                    v = 0.0f;
                    ++repairs.negInf;
                }
            } else if (v < 0.0f) {
                v = 0.0f;
                ++repairs.negative;
            }
        }
    }
    return repairs;
}

}  // namespace heliograph::image
