#include "stages/report/sphere_reference.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "stages/bake/brdf_reference.h"
#include "stages/bake/cube_math.h"

namespace heliograph::report {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr std::uint32_t kAlbedoSize = 64;

}  // namespace

SphereReference::SphereReference(const bake::reference::LatLong& env, std::uint32_t maxWidth,
                                 std::vector<double> roughnesses)
    : roughnesses_(std::move(roughnesses)) {
    std::uint32_t f = 1;
    while (env.width / f > maxWidth && env.height % (2 * f) == 0) f *= 2;
    const bake::reference::LatLong src = f > 1 ? bake::reference::downsample(env, f) : env;
    for (std::uint32_t y = 0; y < src.height; ++y) {
        const double t0 = kPi * y / src.height, t1 = kPi * (y + 1) / src.height;
        const double omega = 2 * kPi / src.width * (std::cos(t0) - std::cos(t1));
        for (std::uint32_t x = 0; x < src.width; ++x) {
            const glm::dvec3 l = src.at(x, y);
            if (l.r <= 0 && l.g <= 0 && l.b <= 0) continue;
            dirs_.push_back(bake::latLongToDirection((x + 0.5) / src.width, (y + 0.5) / src.height));
            power_.push_back(l * omega);
        }
    }
    for (double r : roughnesses_) albedo_.push_back(albedo(r));
}

double SphereReference::Albedo::lerp(const std::vector<double>& t, double mu) {
    const double x = std::clamp(mu * t.size() - 0.5, 0.0, t.size() - 1.0);
    const std::size_t i = std::min<std::size_t>(std::size_t(x), t.size() - 2);
    return t[i] + (t[i + 1] - t[i]) * (x - i);
}

SphereReference::Albedo SphereReference::albedo(double roughness) {
    Albedo a;
    a.roughness = roughness;
    for (std::uint32_t i = 0; i < kAlbedoSize; ++i) {
        const double mu = (i + 0.5) / kAlbedoSize;
        const glm::dvec2 ab = bake::lutReferenceFp64(mu, roughness);
        a.a.push_back(ab.x);
        a.b.push_back(ab.y);
        a.average += 2.0 * (ab.x + ab.y) * mu / kAlbedoSize;  // midpoint rule in mu
    }
    return a;
}

SurfaceSums SphereReference::surfaceSums(const glm::dvec3& n, const glm::dvec3& v) const {
    const double NoV = std::clamp(glm::dot(n, v), 1e-4, 1.0);
    const std::size_t lobes = roughnesses_.size();
    std::vector<double> a2(lobes), viewTerm(lobes);
    for (std::size_t k = 0; k < lobes; ++k) {
        const double a = std::max(roughnesses_[k] * roughnesses_[k], 1e-4);
        a2[k] = a * a;
        viewTerm[k] = std::sqrt(NoV * NoV * (1 - a2[k]) + a2[k]);
    }
    SurfaceSums s;
    s.lobes.resize(lobes);
    for (std::size_t i = 0; i < dirs_.size(); ++i) {
        const glm::dvec3& l = dirs_[i];
        const double NoL = glm::dot(n, l);
        if (NoL <= 0) continue;
        const glm::dvec3 h = glm::normalize(v + l);
        const double NoH = std::clamp(glm::dot(n, h), 0.0, 1.0), VoH = std::clamp(glm::dot(v, h), 0.0, 1.0);
        const double m = 1.0 - VoH, w = m * m * m * m * m;
        const glm::dvec3 p = power_[i] * NoL;
        s.cosine += p;
        s.cosineSchlick += p * w;
        for (std::size_t k = 0; k < lobes; ++k) {
            const double d = NoH * NoH * (a2[k] - 1.0) + 1.0;
            const double D = a2[k] / (kPi * d * d);
            const double vis = 0.5 / (NoL * viewTerm[k] + NoV * std::sqrt(NoL * NoL * (1 - a2[k]) + a2[k]));
            const glm::dvec3 spec = p * (D * vis);
            s.lobes[k].specular += spec;
            s.lobes[k].specularSchlick += spec * w;
            s.lobes[k].multiple += p * (1.0 - albedo_[k].at(NoL));
        }
    }
    return s;
}

glm::dvec3 SphereReference::radiance(const SurfaceSums& s, std::size_t lobe, double NoV, const SphereMaterial& m,
                                     bool multiple) const {
    NoV = std::clamp(NoV, 1e-4, 1.0);
    const glm::dvec3 f0 = glm::mix(glm::dvec3(m.dielectricF0), m.baseColor, m.metallic);
    const SurfaceSums::Lobe& l = s.lobes[lobe];
    // F = f0 + (1 - f0) w, so the specular sum is f0 S + (1 - f0) S_w and the Lambertian's
    // (1 - F) is (1 - f0)(1 - w).
    const glm::dvec3 diffuse = m.baseColor * (1.0 - m.metallic) / kPi;
    const glm::dvec3 specular = f0 * l.specular + (1.0 - f0) * l.specularSchlick;
    if (!multiple) return specular + (1.0 - f0) * (s.cosine - s.cosineSchlick) * diffuse;
    const Albedo& e = albedo_[lobe];
    const glm::dvec3 fAvg = f0 + (1.0 - f0) / 21.0;
    const glm::dvec3 fMs = fAvg * fAvg * e.average / (1.0 - fAvg * (1.0 - e.average));
    const double lost = 1.0 - e.at(NoV);
    // The lobe's directional albedo is fMs (1 - E(mu_o)): integral (1 - E(mu)) mu = pi (1 - E_avg) / pi.
    const glm::dvec3 specularAlbedo = f0 * e.scale(NoV) + e.bias(NoV) + fMs * lost;
    return specular + fMs * lost / (kPi * (1.0 - e.average)) * l.multiple +
           glm::max(1.0 - specularAlbedo, 0.0) * s.cosine * diffuse;
}

bool hitUnitSphere(const glm::dvec3& o, const glm::dvec3& d, glm::dvec3& hit) {
    const double b = glm::dot(o, d), c = glm::dot(o, o) - 1.0, disc = b * b - c;
    if (disc < 0) return false;
    const double t = -b - std::sqrt(disc);
    if (t <= 0) return false;
    hit = o + t * d;
    return true;
}

}  // namespace heliograph::report
