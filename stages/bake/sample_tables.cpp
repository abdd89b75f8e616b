#include "stages/bake/sample_tables.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "stages/bake/cube_math.h"

namespace heliograph::bake {
namespace {
constexpr double kPi = std::numbers::pi;

double radicalInverse(std::uint32_t bits) {
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return double(bits) * 2.3283064365386963e-10;
}

void push(SampleTable& t, double x, double y, double z, double lod, double w) {
    t.data.insert(t.data.end(), {float(x), float(y), float(z), float(lod), float(w), 0.0f, 0.0f, 0.0f});
    t.count++;
    t.weightSum += w;
}
}  // namespace

void hammersley(std::uint32_t i, std::uint32_t n, double& x, double& y) {
    x = (i + 0.5) / n;
    y = radicalInverse(i);
}

double filteredLod(double pdf, std::uint32_t n, std::uint32_t envSize, double maxLod, double bias) {
    double omegaS = 1.0 / (double(n) * std::max(pdf, 1e-300));
    double omegaP = 4.0 * kPi / (6.0 * double(envSize) * envSize);
    return std::clamp(0.5 * std::log2(omegaS / omegaP) + bias, 0.0, maxLod);
}

SampleTable irradianceSamples(std::uint32_t n, std::uint32_t envSize, std::uint32_t envMips, bool fis, double lodBias) {
    SampleTable t;
    for (std::uint32_t i = 0; i < n; ++i) {
        double u, v;
        hammersley(i, n, u, v);
        // Malley's method: uniform on the disc, projected up; pdf = cos / pi.
        double r = std::sqrt(v), phi = 2.0 * kPi * u;
        double z = std::sqrt(std::max(0.0, 1.0 - v));
        double lod = fis ? filteredLod(z / kPi, n, envSize, envMips - 1.0, lodBias) : 0.0;
        push(t, r * std::cos(phi), r * std::sin(phi), z, lod, 1.0);
    }
    return t;
}

SampleTable ggxSamples(std::uint32_t n, double roughness, std::uint32_t envSize, std::uint32_t envMips, bool fis,
                       double lodBias) {
    SampleTable t;
    const double alpha = roughness * roughness;
    for (std::uint32_t i = 0; i < n; ++i) {
        double u, v;
        hammersley(i, n, u, v);
        double phi = 2.0 * kPi * u;
        // (a-1)(a+1) rather than a*a-1: better accuracy as alpha -> 1.
        double denom = 1.0 + (alpha - 1.0) * ((alpha + 1.0) * v);
        // sin^2 from its own closed form: 1 - cos^2 cancels for small alpha.
        double cosH = std::sqrt((1.0 - v) / denom), sinH = std::sqrt(alpha * alpha * v / denom);
        // L = 2 (N.H) H - N in the frame where N = z.
        double hx = sinH * std::cos(phi), hy = sinH * std::sin(phi), hz = cosH;
        double lx = 2.0 * hz * hx, ly = 2.0 * hz * hy, lz = 2.0 * hz * hz - 1.0;
        if (lz <= 0.0) continue;
        double lod = 0.0;
        if (fis) {
            // pdf of L for v = n: D(h) NoH / (4 VoH) = D(h) / 4.
            double a2 = alpha * alpha;
            double d = (cosH * a2 - cosH) * cosH + 1.0;
            double D = a2 / (kPi * d * d);
            lod = filteredLod(D / 4.0, n, envSize, envMips - 1.0, lodBias);
        }
        push(t, lx, ly, lz, lod, lz);
    }
    return t;
}

}  // namespace heliograph::bake

namespace heliograph::bake {

std::vector<float> cubeTexelTable(std::uint32_t size) {
    std::vector<float> out;
    out.reserve(std::size_t(6) * size * size * 4);
    for (std::uint32_t face = 0; face < 6; ++face)
        for (std::uint32_t y = 0; y < size; ++y)
            for (std::uint32_t x = 0; x < size; ++x) {
                glm::dvec3 d = cubeDirection(face, (x + 0.5) / size, (y + 0.5) / size);
                out.insert(out.end(), {float(d.x), float(d.y), float(d.z), float(cubeTexelSolidAngle(x, y, size))});
            }
    return out;
}

std::vector<float> cubeTileCones(std::uint32_t size) {
    // A texel's corners lie within ~(pi/2)/size * sqrt(2) of its centre near a face centre and
    // less elsewhere; 1.2x that is a safe angular radius for every texel.
    const double texelRadius = 1.2 * std::sqrt(2.0) * (std::numbers::pi / 2.0) / size;
    return directionCones(cubeTexelTable(size), 4, texelRadius);
}

std::vector<float> directionCones(const std::vector<float>& table, std::size_t stride, double extraRadius) {
    std::vector<float> out;
    const std::size_t n = table.size() / stride;
    auto dir = [&](std::size_t i) { return glm::dvec3(table[stride * i], table[stride * i + 1], table[stride * i + 2]); };
    for (std::size_t base = 0; base < n; base += 64) {
        const std::size_t end = std::min(n, base + 64);
        glm::dvec3 sum(0.0);
        for (std::size_t i = base; i < end; ++i) sum += dir(i);
        // Directions that cancel out have no useful axis: a cone of the whole sphere.
        const double len = glm::length(sum);
        const glm::dvec3 axis = len > 1e-9 ? sum / len : glm::dvec3(0, 0, 1);
        double spread = len > 1e-9 ? 0.0 : std::numbers::pi;
        for (std::size_t i = base; i < end; ++i)
            spread = std::max(spread, std::acos(std::clamp(glm::dot(axis, dir(i)), -1.0, 1.0)));
        out.insert(out.end(), {float(axis.x), float(axis.y), float(axis.z), float(spread + extraRadius)});
    }
    return out;
}

std::vector<std::pair<double, double>> gaussLegendre(std::uint32_t n) {
    std::vector<std::pair<double, double>> out(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        // Newton's method on P_n from the Chebyshev-like initial guess; converges in a few steps.
        double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
        double dp = 1.0;
        for (int iter = 0; iter < 100; ++iter) {
            double p0 = 1.0, p1 = x;
            for (std::uint32_t k = 2; k <= n; ++k) {
                double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = n * (x * p1 - p0) / (x * x - 1.0);
            double dx = p1 / dp;
            x -= dx;
            if (std::abs(dx) < 1e-15) break;
        }
        double w = 2.0 / ((1.0 - x * x) * dp * dp);
        // Map [-1, 1] -> [0, 1].
        out[n - 1 - i] = {0.5 * (x + 1.0), 0.5 * w};
    }
    return out;
}

}  // namespace heliograph::bake
