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

namespace {

SourceIntegrator::Rows pixelRows(const LatLong& img) {
    SourceIntegrator::Rows r;
    for (std::uint32_t y = 0; y < img.height; ++y) {
        double t0 = std::numbers::pi * y / img.height, t1 = std::numbers::pi * (y + 1) / img.height;
        r.omega.push_back(2.0 * std::numbers::pi / img.width * (std::cos(t0) - std::cos(t1)));
        // Half the pixel's diagonal (the widest arc across it, at its widest latitude), 1 % more.
        const double dPhi = 2.0 * std::numbers::pi / img.width * std::max(std::sin(t0), std::sin(t1));
        const double dTheta = t1 - t0;
        r.sinRadius.push_back(std::sin(std::min(0.5 * 1.01 * std::hypot(dPhi, dTheta), 0.5 * std::numbers::pi)));
    }
    return r;
}

// The kernel over pixel (x, y) of img split into k x k sub-pixels of constant radiance.
template <typename Kernel>
void splitPixel(const LatLong& img, std::uint32_t x, std::uint32_t y, std::uint32_t k, Kernel kernel,
                glm::dvec3& sum, double& wsum) {
    const glm::dvec3 radiance = img.at(x, y);
    for (std::uint32_t j = 0; j < k; ++j) {
        const double t0 = std::numbers::pi * (y + double(j) / k) / img.height;
        const double t1 = std::numbers::pi * (y + double(j + 1) / k) / img.height;
        const double omega = 2.0 * std::numbers::pi / (img.width * double(k)) * (std::cos(t0) - std::cos(t1));
        for (std::uint32_t i = 0; i < k; ++i) {
            const glm::dvec3 l = latLongToDirection((x + (i + 0.5) / k) / img.width, (y + (j + 0.5) / k) / img.height);
            const double w = kernel(l) * omega;
            sum += radiance * w;
            wsum += w;
        }
    }
}

constexpr std::uint32_t kSplit = 8;
constexpr double kBrightFactor = 4.0;  // x the mean luminance

double luminance(const glm::dvec3& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

// Pixels above kBrightFactor x the mean luminance (solid-angle weighted).
std::vector<bool> brightPixels(const LatLong& img, const SourceIntegrator::Rows& rows) {
    double power = 0;
    for (std::uint32_t y = 0; y < img.height; ++y)
        for (std::uint32_t x = 0; x < img.width; ++x) power += luminance(img.at(x, y)) * rows.omega[y];
    const double cut = kBrightFactor * power / (4.0 * std::numbers::pi);
    std::vector<bool> out(std::size_t(img.width) * img.height);
    for (std::uint32_t y = 0; y < img.height; ++y)
        for (std::uint32_t x = 0; x < img.width; ++x) out[std::size_t(y) * img.width + x] = luminance(img.at(x, y)) > cut;
    return out;
}

}  // namespace

SourceIntegrator::SourceIntegrator(const LatLong& src, const LatLong* fine)
    : src_(src), fine_(fine), rows_(pixelRows(src)) {
    dirs_.resize(std::size_t(src.width) * src.height);
    for (std::uint32_t y = 0; y < src.height; ++y)
        for (std::uint32_t x = 0; x < src.width; ++x)
            dirs_[std::size_t(y) * src.width + x] = latLongToDirection((x + 0.5) / src.width, (y + 0.5) / src.height);
    bright_ = brightPixels(src, rows_);
    if (fine_) {
        fineRows_ = pixelRows(*fine_);
        fineBright_ = brightPixels(*fine_, fineRows_);
    }
}

// kernel(l): the weight per solid angle, 0 below the horizon. Pixels whose centre is within
// acos(coreCos) of n are refined too (coreCos > 1: none).
template <typename Kernel>
void SourceIntegrator::integrate(const glm::dvec3& n, double coreCos, Kernel kernel, glm::dvec3& sum,
                                 double& wsum) const {
    const std::uint32_t f = fine_ ? fine_->width / src_.width : 1;
    for (std::uint32_t y = 0; y < src_.height; ++y) {
        const double band = rows_.sinRadius[y];
        for (std::uint32_t x = 0; x < src_.width; ++x) {
            const std::size_t i = std::size_t(y) * src_.width + x;
            const glm::dvec3& l = dirs_[i];
            const double c = glm::dot(n, l);
            if (c <= -band) continue;
            // Only bright pixels and a narrow lobe's core are worth refining: a dim pixel's
            // share of the horizon kink is negligible (the sky is smooth at a pixel's scale).
            const bool core = c >= coreCos;
            if (!core && !bright_[i]) {
                if (c > 0) {
                    const double w = kernel(l) * rows_.omega[y];
                    sum += src_.at(x, y) * w;
                    wsum += w;
                }
                continue;
            }
            if (!fine_) {
                if (core || c < band) {
                    splitPixel(src_, x, y, kSplit, kernel, sum, wsum);
                } else {
                    const double w = kernel(l) * rows_.omega[y];
                    sum += src_.at(x, y) * w;
                    wsum += w;
                }
                continue;
            }
            for (std::uint32_t Y = y * f; Y < (y + 1) * f; ++Y)
                for (std::uint32_t X = x * f; X < (x + 1) * f; ++X) {
                    const glm::dvec3 lf = latLongToDirection((X + 0.5) / fine_->width, (Y + 0.5) / fine_->height);
                    const double cf = glm::dot(n, lf), bandF = fineRows_.sinRadius[Y];
                    if (cf <= -bandF) continue;
                    if (cf < bandF && fineBright_[std::size_t(Y) * fine_->width + X]) {
                        splitPixel(*fine_, X, Y, kSplit, kernel, sum, wsum);
                    } else if (cf > 0) {
                        const double w = kernel(lf) * fineRows_.omega[Y];
                        sum += fine_->at(X, Y) * w;
                        wsum += w;
                    }
                }
        }
    }
}

glm::dvec3 SourceIntegrator::irradiance(const glm::dvec3& n) const {
    glm::dvec3 sum(0.0);
    double wsum = 0.0;
    integrate(n, 2.0, [&](const glm::dvec3& l) { return std::max(0.0, glm::dot(n, l)); }, sum, wsum);
    return sum / std::numbers::pi;
}

glm::dvec3 SourceIntegrator::prefiltered(const glm::dvec3& n, double roughness) const {
    const double a = roughness * roughness, a2 = a * a;
    // A lobe narrow against the pixels (its core, 6 alpha, under 30 degrees) is refined there too.
    const double pixel = std::numbers::pi / src_.height;
    const double core = 6.0 * a + 2.0 * pixel;
    const double coreCos = core < std::numbers::pi / 6 ? std::cos(core) : 2.0;
    glm::dvec3 sum(0.0);
    double wsum = 0.0;
    integrate(n, coreCos, [&](const glm::dvec3& l) {
        const double NoL = glm::dot(n, l);
        if (NoL <= 0) return 0.0;
        const double NoH2 = 0.5 * (1.0 + NoL);  // h = (n + l) / |n + l|
        const double d = NoH2 * (a2 - 1.0) + 1.0;
        return a2 / (std::numbers::pi * d * d) * NoL;
    }, sum, wsum);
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
