// Comparing our renders with Storm's baseline images, the way the images were made: OpenUSD's
// test harness writes the colour AOV's linear values straight into 8-bit PNGs (no tone mapping,
// no sRGB encoding: its clear colour (1, 0.5, 0.1) reads (255, 127, 25)), so our linear frame is
// clamped and quantized the same way before any difference is taken.
#pragma once

#include <array>
#include <filesystem>
#include <string>

#include "formats/image/float_image.h"

namespace heliograph::storm {

struct ChannelAgreement {
    double mean = 0;  // mean |ours - theirs|, in 8-bit steps
    double p95 = 0;   // 95th percentile of |ours - theirs|, in 8-bit steps
};

struct Agreement {
    std::array<ChannelAgreement, 3> rgb;
    double worstMean() const;
    double worstP95() const;
    std::string describe() const;  // "mean r/g/b 3.1/2.9/4.0, p95 9/8/12"
};

// A linear RGB(A) image as Storm's harness writes its colour AOV: clamp to [0, 1], times 255,
// truncated; returned as 0..1 floats in 8-bit steps.
image::FloatImage quantizeLinear(const image::FloatImage& linear);

// Per-channel agreement of two images of one size (values 0..1; only RGB is compared).
Agreement compare(const image::FloatImage& a, const image::FloatImage& b);

// A PNG of `ours`, `theirs` and 4 x |ours - theirs| side by side (all 0..1 values as they are).
void writeContactSheet(const std::filesystem::path& path, const image::FloatImage& ours,
                       const image::FloatImage& theirs);

}  // namespace heliograph::storm
