#include "formats/video/gif_palette.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace heliograph::video {
namespace {

constexpr int kHistBits = 6;
constexpr int kHistCells = 1 << (3 * kHistBits);
constexpr int kMapBits = 7;  // the mapper's cache is finer than the histogram: less added error

int histCell(int r, int g, int b) {
    constexpr int s = 8 - kHistBits;
    return ((r >> s) << (2 * kHistBits)) | ((g >> s) << kHistBits) | (b >> s);
}

int channelOf(int cell, int axis) { return (cell >> (kHistBits * (2 - axis))) & ((1 << kHistBits) - 1); }

// A box of histogram cells (their indices), with its pixel count and squared error.
struct Box {
    std::vector<int> cells;
    std::uint64_t pixels = 0;
    double error = 0;  // sum over pixels of |colour - mean|^2, estimated from cell means
    int axis = 0;      // the axis of largest spread, along which it splits
};

}  // namespace

PaletteBuilder::PaletteBuilder() : count_(kHistCells, 0), sum_(kHistCells, {0, 0, 0}) {}

void PaletteBuilder::add(const std::uint8_t* rgb, std::size_t pixels) {
    for (std::size_t i = 0; i < pixels; ++i, rgb += 3) {
        const int c = histCell(rgb[0], rgb[1], rgb[2]);
        ++count_[c];
        for (int k = 0; k < 3; ++k) sum_[c][k] += rgb[k];
    }
}

Palette PaletteBuilder::build(int maxColors) const {
    if (maxColors < 2 || maxColors > 256) throw std::invalid_argument("palette size must be in 2..256");
    auto mean = [&](int cell, int axis) { return double(sum_[cell][axis]) / double(count_[cell]); };
    auto measure = [&](Box& b) {
        b.pixels = 0;
        double s[3] = {0, 0, 0}, s2[3] = {0, 0, 0};
        for (int c : b.cells) {
            b.pixels += count_[c];
            for (int k = 0; k < 3; ++k) {
                const double m = mean(c, k);
                s[k] += m * count_[c];
                s2[k] += m * m * count_[c];
            }
        }
        double best = -1;
        b.error = 0;
        for (int k = 0; k < 3; ++k) {
            const double var = s2[k] - s[k] * s[k] / double(std::max<std::uint64_t>(1, b.pixels));
            b.error += var;
            if (var > best) best = var, b.axis = k;
        }
    };
    std::vector<Box> boxes(1);
    for (int c = 0; c < kHistCells; ++c)
        if (count_[c]) boxes[0].cells.push_back(c);
    if (boxes[0].cells.empty()) return Palette{{{0, 0, 0}}};
    measure(boxes[0]);
    // Split the box with the largest squared error at the pixel median of its widest axis,
    // until there are maxColors boxes or no box holds two cells.
    while (int(boxes.size()) < maxColors) {
        auto it = std::max_element(boxes.begin(), boxes.end(), [](const Box& a, const Box& b) {
            return (a.cells.size() > 1 ? a.error : -1.0) < (b.cells.size() > 1 ? b.error : -1.0);
        });
        if (it->cells.size() < 2) break;
        Box& b = *it;
        std::sort(b.cells.begin(), b.cells.end(), [&](int x, int y) {
            return channelOf(x, b.axis) != channelOf(y, b.axis) ? channelOf(x, b.axis) < channelOf(y, b.axis)
                                                                  : x < y;
        });
        std::uint64_t half = 0, target = b.pixels / 2;
        std::size_t split = 0;
        while (split + 1 < b.cells.size() && half + count_[b.cells[split]] <= target) half += count_[b.cells[split++]];
        split = std::max<std::size_t>(split, 1);
        Box other;
        other.cells.assign(b.cells.begin() + std::ptrdiff_t(split), b.cells.end());
        b.cells.resize(split);
        measure(b);
        measure(other);
        boxes.push_back(std::move(other));
    }
    Palette p;
    for (const Box& b : boxes) {
        double s[3] = {0, 0, 0};
        for (int c : b.cells)
            for (int k = 0; k < 3; ++k) s[k] += double(sum_[c][k]);
        std::array<std::uint8_t, 3> rgb{};
        for (int k = 0; k < 3; ++k) rgb[k] = std::uint8_t(std::lround(s[k] / double(b.pixels)));
        p.colors.push_back(rgb);
    }
    return p;
}

PaletteMapper::PaletteMapper(Palette palette, float ditherAmplitude)
    : palette_(std::move(palette)), amplitude_(ditherAmplitude), cache_(std::size_t(1) << (3 * kMapBits), -1) {
    if (palette_.colors.empty() || palette_.colors.size() > 256) throw std::invalid_argument("palette: 1..256 colours");
}

std::uint8_t PaletteMapper::nearest(int r, int g, int b) {
    constexpr int s = 8 - kMapBits;
    const std::size_t cell = (std::size_t(r >> s) << (2 * kMapBits)) | (std::size_t(g >> s) << kMapBits) | (b >> s);
    if (cache_[cell] >= 0) return std::uint8_t(cache_[cell]);
    // The cell's centre stands for every colour in it (at most 1 code away per channel).
    const int half = (1 << s) / 2;
    const int cr = ((r >> s) << s) + half, cg = ((g >> s) << s) + half, cb = ((b >> s) << s) + half;
    int best = 0, bestD = 1 << 30;
    for (std::size_t i = 0; i < palette_.colors.size(); ++i) {
        const auto& c = palette_.colors[i];
        // Channel weights 2:4:3, a cheap stand-in for perceived difference (green matters most).
        const int dr = cr - c[0], dg = cg - c[1], db = cb - c[2];
        const int d = 2 * dr * dr + 4 * dg * dg + 3 * db * db;
        if (d < bestD) bestD = d, best = int(i);
    }
    cache_[cell] = std::int16_t(best);
    return std::uint8_t(best);
}

std::vector<std::uint8_t> PaletteMapper::map(const std::uint8_t* rgb, int width, int height) {
    static constexpr int kBayer[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};
    std::vector<std::uint8_t> out(std::size_t(width) * std::size_t(height));
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::size_t i = std::size_t(y) * std::size_t(width) + std::size_t(x);
            const int d = int(std::lround(amplitude_ * ((kBayer[y & 3][x & 3] + 0.5f) / 8.0f - 1.0f)));
            auto ch = [&](int k) { return std::clamp(int(rgb[3 * i + std::size_t(k)]) + d, 0, 255); };
            out[i] = nearest(ch(0), ch(1), ch(2));
        }
    return out;
}

}  // namespace heliograph::video
