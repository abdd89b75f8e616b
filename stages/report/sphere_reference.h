// An exact reference for the renderer's image-based lighting: the outgoing radiance of a sphere's
// surface point under an environment, by brute force over every texel of the environment (a
// lat-long, box-downsampled to at most a given width, each texel at its exact solid angle), for
// the BRDF the renderer's direct lights use: GGX D, height-correlated Smith visibility, Schlick
// Fresnel at v.h, plus the Lambertian (1 - F)(1 - metallic) base colour / pi. Single scattering,
// which the seed's split sum approximates (--shading seed), and Kulla & Conty's 2017
// multiple-scattering lobe, which the default's energy compensation approximates: the energy the
// single-scattering lobe loses, (1 - E(mu_o))(1 - E(mu_i)) / (pi (1 - E_avg)), tinted by
// F_avg^2 E_avg / (1 - F_avg (1 - E_avg)). E(mu) comes from the LUT's fp64 reference
// (brdf_reference.h), not from any baked table.
//
// The sums are split so that one pass over the environment serves every material of a
// roughness: with F = F0 + (1 - F0) w(v.h), w = (1 - v.h)^5, the radiance is linear in F0 and
// the base colour (surfaceSums() then radiance()).
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "stages/bake/reference.h"

namespace heliograph::report {

struct SphereMaterial {
    glm::dvec3 baseColor{1.0};
    double metallic = 1.0, roughness = 0.5;
    double dielectricF0 = 0.04;  // ior 1.5, the renderer's default
};

// The environment's radiance at one surface point (n, v), integrated against the pieces of the
// BRDF, each an RGB sum of L(l) x (weight) x NoL x solid angle over NoL > 0.
struct SurfaceSums {
    glm::dvec3 cosine{0.0};         // 1
    glm::dvec3 cosineSchlick{0.0};  // w(v.h)
    struct Lobe {
        glm::dvec3 specular{0.0};         // D Vis
        glm::dvec3 specularSchlick{0.0};  // D Vis w(v.h)
        glm::dvec3 multiple{0.0};         // 1 - E(NoL)
    };
    std::vector<Lobe> lobes;  // one per roughness asked for
};

class SphereReference {
public:
    // One lobe per roughness in `roughnesses`.
    SphereReference(const bake::reference::LatLong& env, std::uint32_t maxWidth, std::vector<double> roughnesses);

    // The sums at (n, v) (unit vectors, environment frame); thread-safe.
    SurfaceSums surfaceSums(const glm::dvec3& n, const glm::dvec3& v) const;

    // The radiance towards v of a material of roughness roughnesses()[lobe] (m.roughness is
    // not read). Without `multiple` (the seed's model): single scattering and the Lambertian
    // weighted by 1 - F(v.h) per light direction. With it (the default's model): the
    // multiple-scattering lobe is added, and the Lambertian gets the energy both specular lobes
    // leave towards v, 1 - E_spec(mu_o) with E_spec = f0 A + B + F_ms (1 - E) exactly
    // (Fdez-Aguera 2019's diffuse weight, whose split-sum estimate the default renders).
    glm::dvec3 radiance(const SurfaceSums& sums, std::size_t lobe, double NoV, const SphereMaterial& m,
                        bool multiple) const;

    const std::vector<double>& roughnesses() const { return roughnesses_; }

    std::size_t texels() const { return dirs_.size(); }

    // The single-scattering directional albedo split as the LUT splits it, E(mu) = f0 A + B for
    // Schlick's F (white: E = A + B), and E's cosine-weighted mean.
    struct Albedo {
        double roughness = 0;
        std::vector<double> a, b;  // at mu = (i + 0.5) / size
        double average = 0;        // E_avg = 2 integral E(mu) mu dmu, white
        double scale(double mu) const { return lerp(a, mu); }
        double bias(double mu) const { return lerp(b, mu); }
        double at(double mu) const { return scale(mu) + bias(mu); }
        static double lerp(const std::vector<double>& t, double mu);
    };
    static Albedo albedo(double roughness);

private:
    std::vector<glm::dvec3> dirs_, power_;  // texel direction, radiance x solid angle
    std::vector<double> roughnesses_;
    std::vector<Albedo> albedo_;  // per lobe
};

// The primary ray's first hit on the unit sphere at the origin, or false.
bool hitUnitSphere(const glm::dvec3& origin, const glm::dvec3& dir, glm::dvec3& hit);

}  // namespace heliograph::report
