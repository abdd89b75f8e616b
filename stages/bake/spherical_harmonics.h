// Irradiance as 3-band spherical harmonics (Ramamoorthi & Hanrahan 2001): the environment is
// projected onto the 9 real SH basis functions with exact cube-texel solid angles, convolved with
// the clamped cosine (A0 = pi, A1 = 2pi/3, A2 = pi/4) and evaluated per output texel. A sinc^4
// window (Filament's) narrowed until the result has no negative lobe keeps small bright sources
// from ringing below zero. One of the estimators `heliograph report` compares
// (`--irradiance sh`); exact for environments of degree <= 2, e.g. a + b.w.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace heliograph::bake {

using Sh9 = std::array<glm::dvec3, 9>;

// Projection of an RGBA cube level (face size `size`, faces consecutive) onto SH9.
Sh9 projectSh9(const std::vector<float>& level, std::uint32_t size);

// E(n)/pi from radiance coefficients, with per-band window factors.
glm::dvec3 irradianceSh9(const Sh9& radiance, const glm::dvec3& n, const std::array<double, 3>& window = {1, 1, 1});

// The widest sinc^4 window (cutoff searched in [3, 13], 1 = no window) whose irradiance is >= 0
// at every texel direction of a `probeSize` cube; {1, 1, 1} when none is needed.
std::array<double, 3> deringingWindow(const Sh9& radiance, std::uint32_t probeSize = 16);

// The irradiance cube (RGBA, faces consecutive) of face size `size`.
std::vector<float> irradianceCubeSh9(const Sh9& radiance, std::uint32_t size, const std::array<double, 3>& window);

}  // namespace heliograph::bake
