#include "formats/video/gif_palette.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace heliograph::video {
namespace {

// An image of exactly `k` distinct colours, spread over the cube.
std::vector<std::uint8_t> distinctColours(int k, int pixelsEach) {
    std::vector<std::uint8_t> rgb;
    for (int i = 0; i < k; ++i)
        for (int p = 0; p < pixelsEach; ++p) {
            rgb.push_back(std::uint8_t((i * 37) % 256));
            rgb.push_back(std::uint8_t((i * 101 + 13) % 256));
            rgb.push_back(std::uint8_t((i * 53 + 200) % 256));
        }
    return rgb;
}

TEST(GifPalette, FewerColoursThanEntriesAreKeptExactly) {
    // 200 colours, none sharing a 6-bit histogram cell: median cut must give each its own box.
    auto rgb = distinctColours(200, 3);
    std::set<int> cells;
    for (std::size_t i = 0; i < rgb.size(); i += 3) cells.insert((rgb[i] >> 2) << 12 | (rgb[i + 1] >> 2) << 6 | rgb[i + 2] >> 2);
    ASSERT_EQ(cells.size(), 200u) << "test colours must be in distinct cells";
    PaletteBuilder b;
    b.add(rgb.data(), rgb.size() / 3);
    Palette p = b.build(256);
    EXPECT_EQ(p.colors.size(), 200u);
    PaletteMapper m(p, 0.0f);
    auto idx = m.map(rgb.data(), int(rgb.size() / 3), 1);
    for (std::size_t i = 0; i < idx.size(); ++i)
        for (int c = 0; c < 3; ++c) EXPECT_EQ(p.colors[idx[i]][c], rgb[3 * i + c]) << "pixel " << i;
}

TEST(GifPalette, AGradientQuantisesWithinTheBoxSize) {
    // A uniform 4096-colour cube into 256 colours. Ideal boxes of equal volume have sides of
    // 256 / 256^(1/3) = 40.3 codes, so the mean distance to a box's centre is side / 4 = 10.1
    // codes a channel; median cut must come within 30 % of that.
    std::vector<std::uint8_t> rgb;
    for (int r = 0; r < 16; ++r)
        for (int g = 0; g < 16; ++g)
            for (int b = 0; b < 16; ++b) rgb.insert(rgb.end(), {std::uint8_t(r * 17), std::uint8_t(g * 17), std::uint8_t(b * 17)});
    PaletteBuilder b;
    b.add(rgb.data(), rgb.size() / 3);
    Palette p = b.build(256);
    EXPECT_EQ(p.colors.size(), 256u);
    PaletteMapper m(p, 0.0f);
    auto idx = m.map(rgb.data(), 4096, 1);
    double sum = 0;
    int worst = 0;
    for (std::size_t i = 0; i < idx.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            int e = std::abs(int(p.colors[idx[i]][c]) - int(rgb[3 * i + c]));
            sum += e;
            worst = std::max(worst, e);
        }
    EXPECT_LT(sum / (3.0 * 4096), 13.0);
    EXPECT_LE(worst, 40);
}

TEST(GifPalette, OrderedDitherKeepsTheMeanOfAFlatArea) {
    // A flat colour between two palette entries: dithered, the area's mean lies between them,
    // closer to the true value than either entry alone.
    Palette p{{{100, 100, 100}, {120, 120, 120}}};
    PaletteMapper m(p, 12.0f);
    std::vector<std::uint8_t> rgb(64 * 64 * 3, 108);
    auto idx = m.map(rgb.data(), 64, 64);
    double mean = 0;
    for (auto i : idx) mean += p.colors[i][0];
    mean /= double(idx.size());
    EXPECT_LT(std::fabs(mean - 108.0), 4.0) << mean;
    EXPECT_GT(mean, 100.0);
}

}  // namespace
}  // namespace heliograph::video
