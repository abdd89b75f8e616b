#include "stages/bake/spherical_harmonics.h"

#include "stages/bake/cube_math.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace heliograph::bake {
namespace {

// Real SH basis, bands 0..2, in the usual (l, m) order.
std::array<double, 9> basis(const glm::dvec3& d) {
    const double x = d.x, y = d.y, z = d.z;
    return {0.282094791773878,           0.488602511902920 * y,
            0.488602511902920 * z,       0.488602511902920 * x,
            1.092548430592079 * x * y,   1.092548430592079 * y * z,
            0.315391565252520 * (3 * z * z - 1), 1.092548430592079 * x * z,
            0.546274215296040 * (x * x - y * y)};
}

constexpr int kBand[9] = {0, 1, 1, 1, 2, 2, 2, 2, 2};
// Clamped-cosine convolution A_l divided by pi (irradiance is stored as E / pi).
constexpr double kCosine[3] = {1.0, 2.0 / 3.0, 1.0 / 4.0};

double sinc4(double l, double w) {
    if (l == 0) return 1.0;
    if (l >= w) return 0.0;
    double x = std::numbers::pi * l / w;
    double s = std::sin(x) / x;
    return s * s * s * s;
}

}  // namespace

Sh9 projectSh9(const std::vector<float>& level, std::uint32_t size) {
    Sh9 c{};
    for (std::uint32_t face = 0; face < 6; ++face)
        for (std::uint32_t y = 0; y < size; ++y)
            for (std::uint32_t x = 0; x < size; ++x) {
                glm::dvec3 d = cubeDirection(face, (x + 0.5) / size, (y + 0.5) / size);
                double omega = cubeTexelSolidAngle(x, y, size);
                const float* p = &level[((std::size_t(face) * size + y) * size + x) * 4];
                auto b = basis(d);
                for (int i = 0; i < 9; ++i) c[i] += glm::dvec3(p[0], p[1], p[2]) * (b[i] * omega);
            }
    return c;
}

glm::dvec3 irradianceSh9(const Sh9& c, const glm::dvec3& n, const std::array<double, 3>& window) {
    auto b = basis(n);
    glm::dvec3 e(0.0);
    for (int i = 0; i < 9; ++i) e += c[i] * (b[i] * kCosine[kBand[i]] * window[kBand[i]]);
    return e;
}

std::array<double, 3> deringingWindow(const Sh9& c, std::uint32_t probeSize) {
    auto minimum = [&](const std::array<double, 3>& w) {
        double m = 1e300;
        for (std::uint32_t face = 0; face < 6; ++face)
            for (std::uint32_t y = 0; y < probeSize; ++y)
                for (std::uint32_t x = 0; x < probeSize; ++x) {
                    glm::dvec3 e = irradianceSh9(c, cubeDirection(face, (x + 0.5) / probeSize, (y + 0.5) / probeSize), w);
                    m = std::min({m, e.r, e.g, e.b});
                }
        return m;
    };
    if (minimum({1, 1, 1}) >= 0) return {1, 1, 1};
    auto window = [](double w) { return std::array<double, 3>{1.0, sinc4(1, w), sinc4(2, w)}; };
    // Larger cutoffs window less; binary-search the largest one that keeps the minimum >= 0.
    double lo = 3.0, hi = 13.0;
    if (minimum(window(lo)) < 0) return window(lo);
    for (int i = 0; i < 16; ++i) {
        double mid = 0.5 * (lo + hi);
        (minimum(window(mid)) >= 0 ? lo : hi) = mid;
    }
    return window(lo);
}

std::vector<float> irradianceCubeSh9(const Sh9& c, std::uint32_t size, const std::array<double, 3>& window) {
    std::vector<float> out(std::size_t(6) * size * size * 4, 1.0f);
    for (std::uint32_t face = 0; face < 6; ++face)
        for (std::uint32_t y = 0; y < size; ++y)
            for (std::uint32_t x = 0; x < size; ++x) {
                glm::dvec3 e = glm::max(irradianceSh9(c, cubeDirection(face, (x + 0.5) / size, (y + 0.5) / size), window),
                                        glm::dvec3(0.0));
                float* p = &out[((std::size_t(face) * size + y) * size + x) * 4];
                p[0] = float(e.r), p[1] = float(e.g), p[2] = float(e.b);
            }
    return out;
}

}  // namespace heliograph::bake
