// Independent double-precision references for the bake: brute-force integration over every
// pixel of the lat-long source, each weighted by its exact solid angle. They share nothing with
// the GPU code but the lat-long convention (stages/bake/cube_math.h) and the GGX formula.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace heliograph::test {

struct LatLong {
    std::uint32_t width = 0, height = 0;
    std::vector<float> rgba;  // row 0 = top
    glm::dvec3 at(std::uint32_t x, std::uint32_t y) const {
        const float* p = &rgba[(std::size_t(y) * width + x) * 4];
        return {p[0], p[1], p[2]};
    }
};

LatLong constantLatLong(std::uint32_t width, glm::vec3 value);
// A sun disc of `radiance` and angular radius `radiusDeg` around `dir` over a constant sky.
LatLong sunLatLong(std::uint32_t width, glm::dvec3 dir, double radiusDeg, double radiance, double sky);

// Precomputed pixel directions and solid angles (exact: (2pi/W) (cos theta0 - cos theta1)).
class SourceIntegrator {
public:
    explicit SourceIntegrator(const LatLong& src);
    // E(n) / pi.
    glm::dvec3 irradiance(const glm::dvec3& n) const;
    // The prefiltered radiance with v = n: integral L D(h) NoL / integral D(h) NoL over NoL > 0.
    glm::dvec3 prefiltered(const glm::dvec3& n, double roughness) const;

private:
    const LatLong& src_;
    std::vector<glm::dvec3> dirs_;
    std::vector<double> omega_;
};

// Relative error |a - b| / max(|b|, floor) per channel, maximum over channels.
double relativeError(const glm::dvec3& got, const glm::dvec3& want, double floor = 1e-6);

}  // namespace heliograph::test
