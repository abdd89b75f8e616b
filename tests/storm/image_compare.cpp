#include "tests/storm/image_compare.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "formats/image/image_writers.h"

namespace heliograph::storm {

double Agreement::worstMean() const { return std::max({rgb[0].mean, rgb[1].mean, rgb[2].mean}); }
double Agreement::worstP95() const { return std::max({rgb[0].p95, rgb[1].p95, rgb[2].p95}); }

std::string Agreement::describe() const {
    return fmt::format("mean r/g/b {:.2f}/{:.2f}/{:.2f}, p95 {:.0f}/{:.0f}/{:.0f} (8-bit steps)", rgb[0].mean,
                       rgb[1].mean, rgb[2].mean, rgb[0].p95, rgb[1].p95, rgb[2].p95);
}

image::FloatImage quantizeLinear(const image::FloatImage& in) {
    image::FloatImage out = in;
    // Truncated, as the baselines show: the clear colour's 0.5 reads 127 and its half-float 0.1
    // (0.09998) reads 25.
    for (float& v : out.pixels) v = std::floor(std::clamp(std::isfinite(v) ? v : 0.0f, 0.0f, 1.0f) * 255.0f) / 255.0f;
    return out;
}

Agreement compare(const image::FloatImage& a, const image::FloatImage& b) {
    if (a.width != b.width || a.height != b.height || a.channels < 3 || b.channels < 3)
        throw std::runtime_error(fmt::format("images differ in size: {}x{}x{} and {}x{}x{}", a.width, a.height,
                                             a.channels, b.width, b.height, b.channels));
    Agreement r;
    for (int c = 0; c < 3; ++c) {
        std::vector<std::uint64_t> histogram(256, 0);
        double sum = 0;
        for (int y = 0; y < a.height; ++y)
            for (int x = 0; x < a.width; ++x) {
                const int d = std::min(255, int(std::lround(std::fabs(a.at(x, y, c) - b.at(x, y, c)) * 255.0)));
                ++histogram[std::size_t(d)];
                sum += d;
            }
        const std::uint64_t n = std::uint64_t(a.width) * std::uint64_t(a.height);
        r.rgb[c].mean = sum / double(n);
        std::uint64_t seen = 0;
        for (int d = 0; d < 256; ++d) {
            seen += histogram[std::size_t(d)];
            if (double(seen) >= 0.95 * double(n)) {
                r.rgb[c].p95 = d;
                break;
            }
        }
    }
    return r;
}

void writeContactSheet(const std::filesystem::path& path, const image::FloatImage& ours,
                       const image::FloatImage& theirs) {
    const int w = ours.width, h = ours.height, gap = 4, sheetW = 3 * w + 2 * gap;
    std::vector<std::uint8_t> rgb(std::size_t(sheetW) * std::size_t(h) * 3, 255);
    auto put = [&](int x0, int x, int y, int c, float v) {
        rgb[(std::size_t(y) * std::size_t(sheetW) + std::size_t(x0 + x)) * 3 + std::size_t(c)] =
            std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
    };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) {
                put(0, x, y, c, ours.at(x, y, c));
                put(w + gap, x, y, c, theirs.at(x, y, c));
                put(2 * (w + gap), x, y, c, 4.0f * std::fabs(ours.at(x, y, c) - theirs.at(x, y, c)));
            }
    std::filesystem::create_directories(path.parent_path());
    image::writePng(path, rgb, sheetW, h, 3);
}

}  // namespace heliograph::storm
