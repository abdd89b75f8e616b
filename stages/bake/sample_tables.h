// The per-texel sample sets of the irradiance and prefilter passes, computed once per pass on
// the CPU in double precision and read by shaders/bake/convolve.comp. Each sample is two vec4:
// (tangent-space direction xyz, source mip), (weight, 0, 0, 0); z is along the texel's N.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace heliograph::bake {

struct SampleTable {
    std::vector<float> data;  // 8 floats per sample
    std::uint32_t count = 0;
    double weightSum = 0.0;
};

// Hammersley point i of n, the same sequence as shaders/common/hammersley.glsl.
void hammersley(std::uint32_t i, std::uint32_t n, double& x, double& y);

// Filtered importance sampling (Krivanek & Colbert 2008): the mip whose texel solid angle matches
// the sample's share of the sphere, lod = 0.5 log2(Omega_s / Omega_p) + bias, Omega_s =
// 1 / (n pdf), Omega_p = 4 pi / (6 envSize^2); clamped to [0, maxLod]. GPU Gems 3's bias of 1
// blurs against aliasing; over a residual whose bright texels were extracted (the default bake)
// bias 0 is both sharper and quiet: kFisLodBiasResidual.
inline constexpr double kFisLodBiasPlain = 1.0;
// Measured (2048x1024 -> 512^2, report --compare-seed, against bias 1): studio max error at
// r = 0.2 6.7 % -> 2.6 %, potsdamer mean 0.63 % -> 0.21 %, same time; -0.5 starts to add noise.
inline constexpr double kFisLodBiasResidual = 0.0;
double filteredLod(double pdf, std::uint32_t n, std::uint32_t envSize, double maxLod, double bias);

// Cosine-weighted hemisphere samples for irradiance (E / pi = mean of L). fis = false: lod 0.
SampleTable irradianceSamples(std::uint32_t n, std::uint32_t envSize, std::uint32_t envMips, bool fis,
                              double lodBias = kFisLodBiasPlain);

// GGX samples for prefiltered radiance with v = n (Karis' assumption): L = reflect(-N, H),
// weight NoL; samples under the horizon are dropped. fis = false: lod 0 (the seed's method).
SampleTable ggxSamples(std::uint32_t n, double roughness, std::uint32_t envSize, std::uint32_t envMips, bool fis,
                       double lodBias = kFisLodBiasPlain);

}  // namespace heliograph::bake

namespace heliograph::bake {
// Every texel of a size^2 cube: (direction xyz, exact solid angle) in layer-major, row-major
// order, for shaders/bake/convolve_exact.comp.
std::vector<float> cubeTexelTable(std::uint32_t size);
// For each run of 64 consecutive entries of cubeTexelTable: (axis xyz, half-angle) of a cone
// holding every texel of the run entirely (centres plus each texel's angular radius).
std::vector<float> cubeTileCones(std::uint32_t size);
// For each run of 64 consecutive entries of `table` (each `stride` floats, a direction first):
// (axis xyz, half-angle) of a cone holding their directions, widened by `extraRadius`.
std::vector<float> directionCones(const std::vector<float>& table, std::size_t stride, double extraRadius);

// Gauss-Legendre nodes and weights on [0, 1] (n points; exact for polynomials of degree 2n - 1).
std::vector<std::pair<double, double>> gaussLegendre(std::uint32_t n);
}  // namespace heliograph::bake
