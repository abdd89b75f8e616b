// Reference values of the split-sum LUT (ibl-methods.md section 4: fp64 Gauss-Legendre, 1200^2
// nodes; height-correlated Smith, Schlick Fresnel, alpha = r^2), and a LUT lookup that reads a
// baked table the way a CLAMP_TO_EDGE sampler does.
#pragma once

#include "stages/bake/baker.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>

namespace heliograph::bake {

struct LutReference {
    double NoV, roughness, A, B;
};

inline constexpr std::array<LutReference, 11> kLutReference{{
    {0.5, 0.0, 0.96875, 0.03125},  {0.5, 0.25, 0.95569, 0.03264}, {1.0, 0.5, 0.91579, 0.00003},
    {0.5, 0.5, 0.83492, 0.02235},  {0.25, 0.5, 0.75925, 0.08083}, {0.1, 0.5, 0.75193, 0.13969},
    {0.5, 0.75, 0.65469, 0.00848}, {1.0, 1.0, 0.30682, 0.00003},  {0.5, 1.0, 0.44771, 0.00299},
    {0.1, 1.0, 0.73634, 0.02387},  {0.01, 1.0, 0.91107, 0.04278},
}};

// The LUT's (A, B) at one (NdotV, roughness) by fp64 quadrature over the GGX-sampled estimator
// with the horizon found in closed form (brdf_reference.cpp): `panels` x `nodes` Gauss-Legendre
// points along the GGX CDF, `nodes` along phi. Matches kLutReference to ~1e-6 at the defaults.
glm::dvec2 lutReferenceFp64(double NoV, double roughness, std::uint32_t panels = 8, std::uint32_t nodes = 16);

// Bilinear lookup at (NoV, roughness), texel centres at (i + 0.5) / size, clamped.
inline glm::dvec2 lookupLut(const HostTexture& lut, double NoV, double roughness) {
    const double n = lut.width;
    double x = std::clamp(NoV * n - 0.5, 0.0, n - 1), y = std::clamp(roughness * n - 0.5, 0.0, n - 1);
    auto x0 = static_cast<std::uint32_t>(x), y0 = static_cast<std::uint32_t>(y);
    std::uint32_t x1 = std::min(x0 + 1, lut.width - 1), y1 = std::min(y0 + 1, lut.width - 1);
    double fx = x - x0, fy = y - y0;
    auto at = [&](std::uint32_t xx, std::uint32_t yy) {
        const float* p = lut.levels[0].data() + (std::size_t(yy) * lut.width + xx) * lut.channels;
        return glm::dvec2(p[0], p[1]);
    };
    return glm::mix(glm::mix(at(x0, y0), at(x1, y0), fx), glm::mix(at(x0, y1), at(x1, y1), fx), fy);
}

// Worst |error| of A or B over the reference points.
inline double lutWorstError(const HostTexture& lut) {
    double worst = 0;
    for (const auto& r : kLutReference) {
        glm::dvec2 ab = lookupLut(lut, r.NoV, r.roughness);
        worst = std::max({worst, std::abs(ab.x - r.A), std::abs(ab.y - r.B)});
    }
    return worst;
}

}  // namespace heliograph::bake
