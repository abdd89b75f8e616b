// Independent double-precision references for the bake: brute-force integration over every
// pixel of the lat-long source, each weighted by its exact solid angle. They share nothing with
// the GPU code but the lat-long convention (stages/bake/cube_math.h) and the GGX formula. Tests,
// `heliograph report` and the error estimate in environment.json all measure against these.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace heliograph::bake::reference {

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
// Each pixel is a box of constant radiance. Where the kernel is not smooth across a bright pixel
// (above 4x the mean luminance), it is integrated over the pixel's footprint rather than at its
// centre: a bright pixel that straddles n's horizon (the kink of max(0, n.l): a bright source
// there is partly seen) is split into 8 x 8 sub-pixels, and so is any pixel inside a narrow GGX
// lobe's core. With `fine`, the full-resolution image `src` was box-downsampled from
// (downsample(fine, fine.width / src.width)), bright and core pixels are summed over fine's
// pixels instead (bright ones split again where they straddle the horizon): the cost of the
// coarse image with the accuracy of the fine one where it matters.
class SourceIntegrator {
public:
    explicit SourceIntegrator(const LatLong& src, const LatLong* fine = nullptr);
    // E(n) / pi.
    glm::dvec3 irradiance(const glm::dvec3& n) const;
    // The prefiltered radiance with v = n: integral L D(h) NoL / integral D(h) NoL over NoL > 0.
    glm::dvec3 prefiltered(const glm::dvec3& n, double roughness) const;

    struct Rows {
        std::vector<double> omega;       // pixel solid angle per row
        std::vector<double> sinRadius;   // sin of an angle holding every pixel of the row around its centre
    };

private:
    template <typename Kernel>
    void integrate(const glm::dvec3& n, double coreCos, Kernel kernel, glm::dvec3& sum, double& wsum) const;

    const LatLong& src_;
    const LatLong* fine_;
    std::vector<glm::dvec3> dirs_;
    Rows rows_, fineRows_;
    std::vector<bool> bright_, fineBright_;  // above 4x the mean luminance: refined
};

// The mean radiance over cube texel (x, y) of `face` (face size `size`), by n x n subsamples of
// the source with fp64 bilinear interpolation: the reference for the equirect -> cube pass.
glm::dvec3 cubeTexelAverage(const LatLong& src, std::uint32_t face, std::uint32_t x, std::uint32_t y,
                            std::uint32_t size, std::uint32_t n);

// Box-downsamples a lat-long by an integer factor (power-preserving per row band), for cheaper
// references where the lobe is much wider than a pixel.
LatLong downsample(const LatLong& src, std::uint32_t factor);

// Relative error of a texel: max over channels of |got - want|, divided by the largest channel of
// `want` (channels near zero would otherwise dominate).
double relativeError(const glm::dvec3& got, const glm::dvec3& want, double floor = 1e-6);

}  // namespace heliograph::bake::reference
