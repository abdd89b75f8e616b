// A GIF's colours: one palette for every frame of a loop, chosen by median cut over the pixels of
// all frames (Heckbert 1982, as FFmpeg's palettegen filter does; Debian's FFmpeg packages ship
// libavfilter only with the ffmpeg tool, not as a -dev library, so it is not available here), and
// pixels mapped to it through a 4x4 ordered (Bayer) dither. One palette for the whole loop means
// no palette flicker between frames; an ordered dither, unlike error diffusion, gives a pixel the
// same index in consecutive frames wherever the image does not change, so static parts of the
// turntable (background, floor) do not crawl.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace heliograph::video {

struct Palette {
    std::vector<std::array<std::uint8_t, 3>> colors;  // 1 .. 256 entries
};

// Accumulates the colour histogram of frames, then chooses the palette.
class PaletteBuilder {
public:
    PaletteBuilder();
    // rgb24: pixels * 3 bytes.
    void add(const std::uint8_t* rgb24, std::size_t pixels);
    // At most maxColors (2..256) colours, each the mean of the pixels in its box.
    Palette build(int maxColors = 256) const;

private:
    // 6 bits a channel: 2^18 cells, each with its pixel count and colour sums (the box means
    // are then the exact means of the pixels, not of cell centres).
    std::vector<std::uint32_t> count_;
    std::vector<std::array<std::uint64_t, 3>> sum_;
};

// Maps pixels to palette indices with a 4x4 Bayer dither of +-`ditherAmplitude` codes (0: none,
// nearest colour only). rgb24: width * height * 3 bytes; returns width * height indices.
class PaletteMapper {
public:
    explicit PaletteMapper(Palette palette, float ditherAmplitude = 6.0f);
    std::vector<std::uint8_t> map(const std::uint8_t* rgb24, int width, int height);
    const Palette& palette() const { return palette_; }

private:
    std::uint8_t nearest(int r, int g, int b);
    Palette palette_;
    float amplitude_;
    std::vector<std::int16_t> cache_;  // nearest index per 6-bit cell, -1 = not yet searched
};

}  // namespace heliograph::video
