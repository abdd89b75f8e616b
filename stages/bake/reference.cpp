#include "stages/bake/reference.h"

#include "stages/bake/cube_math.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace heliograph::bake::reference {

LatLong constantLatLong(std::uint32_t width, glm::vec3 v) {
    LatLong l{width, width / 2, {}};
    l.rgba.resize(std::size_t(l.width) * l.height * 4);
    for (std::size_t i = 0; i < std::size_t(l.width) * l.height; ++i) {
        l.rgba[4 * i] = v.r;
        l.rgba[4 * i + 1] = v.g;
        l.rgba[4 * i + 2] = v.b;
        l.rgba[4 * i + 3] = 1.0f;
    }
    return l;
}

LatLong sunLatLong(std::uint32_t width, glm::dvec3 dir, double radiusDeg, double radiance, double sky) {
    LatLong l = constantLatLong(width, glm::vec3(float(sky)));
    double cosR = std::cos(radiusDeg * std::numbers::pi / 180.0);
    for (std::uint32_t y = 0; y < l.height; ++y)
        for (std::uint32_t x = 0; x < l.width; ++x) {
            // 8x8 subsamples per pixel: the disc's energy is then right to well under 1%.
            int inside = 0;
            for (int j = 0; j < 8; ++j)
                for (int i = 0; i < 8; ++i) {
                    glm::dvec3 d = latLongToDirection((x + (i + 0.5) / 8) / l.width, (y + (j + 0.5) / 8) / l.height);
                    inside += glm::dot(d, dir) >= cosR;
                }
            if (inside) {
                float v = float(sky + radiance * inside / 64.0);
                float* p = &l.rgba[(std::size_t(y) * l.width + x) * 4];
                p[0] = p[1] = p[2] = v;
            }
        }
    return l;
}

SourceIntegrator::SourceIntegrator(const LatLong& src) : src_(src) {
    dirs_.resize(std::size_t(src.width) * src.height);
    omega_.resize(src.height);
    for (std::uint32_t y = 0; y < src.height; ++y) {
        double t0 = std::numbers::pi * y / src.height, t1 = std::numbers::pi * (y + 1) / src.height;
        omega_[y] = 2.0 * std::numbers::pi / src.width * (std::cos(t0) - std::cos(t1));
        for (std::uint32_t x = 0; x < src.width; ++x)
            dirs_[std::size_t(y) * src.width + x] =
                latLongToDirection((x + 0.5) / src.width, (y + 0.5) / src.height);
    }
}

glm::dvec3 SourceIntegrator::irradiance(const glm::dvec3& n) const {
    glm::dvec3 sum(0.0);
    for (std::uint32_t y = 0; y < src_.height; ++y)
        for (std::uint32_t x = 0; x < src_.width; ++x) {
            double c = glm::dot(n, dirs_[std::size_t(y) * src_.width + x]);
            if (c > 0) sum += src_.at(x, y) * (c * omega_[y]);
        }
    return sum / std::numbers::pi;
}

glm::dvec3 SourceIntegrator::prefiltered(const glm::dvec3& n, double roughness) const {
    const double a = roughness * roughness, a2 = a * a;
    glm::dvec3 sum(0.0);
    double wsum = 0.0;
    for (std::uint32_t y = 0; y < src_.height; ++y)
        for (std::uint32_t x = 0; x < src_.width; ++x) {
            const glm::dvec3& l = dirs_[std::size_t(y) * src_.width + x];
            double NoL = glm::dot(n, l);
            if (NoL <= 0) continue;
            glm::dvec3 h = glm::normalize(n + l);
            double NoH = glm::dot(n, h);
            double d = NoH * NoH * (a2 - 1.0) + 1.0;
            double D = a2 / (std::numbers::pi * d * d);
            double w = D * NoL * omega_[y];
            sum += src_.at(x, y) * w;
            wsum += w;
        }
    return sum / wsum;
}

glm::dvec3 cubeTexelAverage(const LatLong& src, std::uint32_t face, std::uint32_t x, std::uint32_t y,
                            std::uint32_t size, std::uint32_t n) {
    glm::dvec3 sum(0.0);
    for (std::uint32_t j = 0; j < n; ++j)
        for (std::uint32_t i = 0; i < n; ++i) {
            glm::dvec2 uv = directionToLatLong(cubeDirection(face, (x + (i + 0.5) / n) / size, (y + (j + 0.5) / n) / size));
            // Bilinear with wrap in u and clamp in v, as the bake's sampler does.
            double fx = uv.x * src.width - 0.5, fy = std::clamp(uv.y * src.height - 0.5, 0.0, src.height - 1.0);
            double x0 = std::floor(fx), y0 = std::floor(fy);
            double ax = fx - x0, ay = fy - y0;
            auto wrap = [&](double v) { return std::uint32_t((long long)(v) % (long long)src.width + src.width) % src.width; };
            std::uint32_t xa = wrap(x0), xb = wrap(x0 + 1);
            std::uint32_t ya = std::uint32_t(y0), yb = std::min<std::uint32_t>(ya + 1, src.height - 1);
            sum += glm::mix(glm::mix(src.at(xa, ya), src.at(xb, ya), ax), glm::mix(src.at(xa, yb), src.at(xb, yb), ax), ay);
        }
    return sum / double(n * n);
}

LatLong downsample(const LatLong& src, std::uint32_t f) {
    LatLong out{src.width / f, src.height / f, {}};
    out.rgba.assign(std::size_t(out.width) * out.height * 4, 0.0f);
    for (std::uint32_t y = 0; y < out.height; ++y) {
        // Weight each source row by its solid angle so the band's power is kept.
        double wsum = 0;
        std::vector<double> w(f);
        for (std::uint32_t j = 0; j < f; ++j) {
            double t0 = std::numbers::pi * (y * f + j) / src.height, t1 = std::numbers::pi * (y * f + j + 1) / src.height;
            w[j] = std::cos(t0) - std::cos(t1);
            wsum += w[j];
        }
        for (std::uint32_t x = 0; x < out.width; ++x) {
            glm::dvec3 sum(0.0);
            for (std::uint32_t j = 0; j < f; ++j)
                for (std::uint32_t i = 0; i < f; ++i) sum += src.at(x * f + i, y * f + j) * w[j];
            sum /= wsum * f;
            float* p = &out.rgba[(std::size_t(y) * out.width + x) * 4];
            p[0] = float(sum.r), p[1] = float(sum.g), p[2] = float(sum.b), p[3] = 1.0f;
        }
    }
    return out;
}

double relativeError(const glm::dvec3& got, const glm::dvec3& want, double floor) {
    double scale = std::max({want.r, want.g, want.b, floor});
    return std::max({std::abs(got.r - want.r), std::abs(got.g - want.g), std::abs(got.b - want.b)}) / scale;
}

}  // namespace heliograph::bake::reference
