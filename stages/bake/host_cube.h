// Reading a baked cube on the CPU: bilinear lookups by direction (for lat-long EXR export and
// for tests that compare GPU products with references) and the face-centre texel of a face.
#pragma once

#include "stages/bake/baker.h"

#include <glm/glm.hpp>

namespace heliograph::bake {

// Bilinear sample of `mip` in direction d, clamped at face edges (no cross-face filtering:
// good enough for viewing; tests compare at texel centres).
glm::dvec3 sampleCube(const HostTexture& cube, std::uint32_t mip, const glm::dvec3& d);
// The texel whose centre is direction d (nearest).
glm::dvec3 cubeTexelAt(const HostTexture& cube, std::uint32_t mip, const glm::dvec3& d);
// Resamples one mip of a cube into a width x (width / 2) RGB lat-long image (row 0 = top).
std::vector<float> cubeToLatLong(const HostTexture& cube, std::uint32_t mip, std::uint32_t width);
// Largest finite colour value over every level (alpha excluded), and the count of non-finite ones.
float maxValue(const HostTexture& t, std::uint64_t* nonFinite = nullptr);

}  // namespace heliograph::bake
