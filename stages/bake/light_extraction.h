// Bright-texel extraction for the sampled prefilter mips. Where most of an environment's energy
// sits in a few small sources, GGX importance sampling turns them into noise (26% mean error at
// roughness 0.25 on the studio HDR). The brightest texels of one mip are taken out of the cube
// and added back by an exact sum (shaders/bake/convolve.comp); the remaining low-contrast
// environment samples well.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace heliograph::bake {

struct BrightTexels {
    std::uint32_t size = 0;              // face size of the mip they were taken from
    std::vector<std::uint32_t> indices;  // (face * size + y) * size + x
    std::vector<float> table;            // per texel: (dir xyz, solid angle), (rgb, 0)
    double energyFraction = 0.0;         // share of the environment's luminous power they carry
    std::uint32_t count() const { return static_cast<std::uint32_t>(indices.size()); }
};

// Picks, from an RGBA cube level of face size `size`, the texels brighter than `threshold` x the
// solid-angle-weighted mean luminance, the most energetic first, at most `maxCount`.
BrightTexels extractBrightTexels(const std::vector<float>& level, std::uint32_t size, std::uint32_t maxCount,
                                 double threshold);

// One flag per texel of the mip the bright texels came from (layer-major, row-major): 1 where a
// texel was extracted, 2 where one of its 8 neighbours was (across face edges too).
// shaders/bake/split_bright.comp zeroes the block under each texel flagged 1 in mip 0, so that
// the mip chain rebuilt from it carries exactly the energy the exact sum does not, and reads the
// blocks flagged 2 from the source as boxes: there the cube's bilinear resampling had spread
// light of the extracted blocks that the exact sum counts already.
std::vector<std::uint32_t> extractionMask(const BrightTexels& bright);

// The directions of the `count` most powerful bright texels, most powerful first.
std::vector<glm::vec3> brightestDirections(const BrightTexels& bright, std::size_t count);

}  // namespace heliograph::bake
