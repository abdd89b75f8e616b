// Issue 22 item 5: the renderer's image-based lighting against an exact sphere reference
// (stages/report/sphere_reference.h, render_report.h). The reference is first checked against
// closed forms (a white furnace: single scattering returns the LUT's fp64 E(mu) = A + B, with
// Kulla-Conty's lobe exactly L; a Lambertian returns its albedo), then a gold and a grey sphere
// at several roughnesses are rendered under every shared HDR and compared per NdotV band:
// the default's worst band below the seed's, within the bounds measured (see the test), and
// --shading seed's error reported (it stays the seed's term for term) and seen to exceed 10 %,
// as issue 22 measured. A constant environment checks the renderer itself against the closed
// form (the white furnace).
#include "stages/report/sphere_reference.h"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "formats/image/latlong_loader.h"
#include "stages/bake/brdf_reference.h"
#include "stages/bake/reference.h"
#include "stages/report/render_report.h"
#include "tests/support/gpu_fixture.h"
#include "tests/support/test_paths.h"

namespace heliograph::test {
namespace {

using bake::reference::LatLong;
using report::SphereMaterial;
using report::SphereReference;

glm::dvec3 unit(double x, double y, double z) { return glm::normalize(glm::dvec3(x, y, z)); }

TEST(SphereReference, WhiteFurnace) {
    const LatLong env = bake::reference::constantLatLong(1024, glm::vec3(1.0f));
    const std::vector<double> roughnesses{0.3, 0.6, 0.9};
    SphereReference ref(env, 1024, roughnesses);
    SphereMaterial white;
    white.baseColor = glm::dvec3(1.0);
    white.metallic = 1.0;
    SphereMaterial whiteDielectric = white;
    whiteDielectric.metallic = 0.0;
    const glm::dvec3 n = unit(0.3, 0.8, 0.2);
    for (double NoV : {0.1, 0.45, 0.9}) {
        // v at angle acos(NoV) from n, in the plane of n and a tangent.
        const glm::dvec3 t = glm::normalize(glm::cross(n, glm::dvec3(0, 0, 1)));
        const glm::dvec3 v = NoV * n + std::sqrt(1 - NoV * NoV) * t;
        const report::SurfaceSums sums = ref.surfaceSums(n, v);
        for (std::size_t k = 0; k < roughnesses.size(); ++k) {
            const glm::dvec2 ab = bake::lutReferenceFp64(NoV, roughnesses[k]);
            const glm::dvec3 single = ref.radiance(sums, k, NoV, white, false);
            const glm::dvec3 multiple = ref.radiance(sums, k, NoV, white, true);
            // 128-wide texels at their centres: ~1e-3 of quadrature error at these lobes.
            EXPECT_NEAR(single.g, ab.x + ab.y, 4e-3) << "NoV " << NoV << " r " << roughnesses[k];
            EXPECT_NEAR(multiple.g, 1.0, 4e-3) << "NoV " << NoV << " r " << roughnesses[k];
            // A white dielectric under the default's model: the Lambertian gets exactly what the
            // specular lobes leave, so the furnace returns L too.
            const glm::dvec3 dielectric = ref.radiance(sums, k, NoV, whiteDielectric, true);
            EXPECT_NEAR(dielectric.g, 1.0, 4e-3) << "NoV " << NoV << " r " << roughnesses[k];
        }
    }
}

TEST(SphereReference, LambertianAlbedo) {
    // A constant environment L: the cosine sum is pi L (closed form), the Schlick-weighted one a
    // small part of it, and a dielectric with F0 = 0 returns its pieces as the BRDF composes them.
    const LatLong env = bake::reference::constantLatLong(128, glm::vec3(2.0f));
    SphereReference ref(env, 128, {0.5});
    const glm::dvec3 n(0, 1, 0), v = unit(0.0, 1.0, 0.4);
    const report::SurfaceSums s = ref.surfaceSums(n, v);
    // integral L cos over the hemisphere = pi L.
    EXPECT_NEAR(s.cosine.r, 2.0 * std::numbers::pi, 2e-3);
    EXPECT_GT(s.cosineSchlick.r, 0.0);
    EXPECT_LT(s.cosineSchlick.r, 0.1 * s.cosine.r);
    SphereMaterial grey;
    grey.metallic = 0.0;
    grey.baseColor = glm::dvec3(0.5);
    grey.dielectricF0 = 0.0;
    const glm::dvec3 r = ref.radiance(s, 0, glm::dot(n, v), grey, false);
    // f0 = 0: specular is the Schlick part alone, diffuse (1 - w) albedo / pi.
    const double want = s.lobes[0].specularSchlick.r + (s.cosine.r - s.cosineSchlick.r) * 0.5 / std::numbers::pi;
    EXPECT_NEAR(r.r, want, 1e-12);
    EXPECT_NEAR(r.r, 1.0, 0.05);  // ~ albedo x L = 1, less the Fresnel share
}

TEST(SphereReference, RayHitsUnitSphere) {
    glm::dvec3 hit;
    ASSERT_TRUE(report::hitUnitSphere({0, 0, 4}, {0, 0, -1}, hit));
    EXPECT_NEAR(hit.z, 1.0, 1e-12);
    EXPECT_FALSE(report::hitUnitSphere({0, 2, 4}, {0, 0, -1}, hit));
}

void printBands(const std::string& name, const report::SphereBands& b) {
    std::printf("%s %-7s metallic %.0f r %.1f:", name.c_str(), b.seedShading ? "seed" : "default", b.metallic,
                b.roughness);
    for (int k = 0; k < report::kNdotVBands; ++k) std::printf(" %+6.1f%% (%d)", 100 * b.error[k], b.pixels[k]);
    std::printf("\n");
}

class SphereRender : public GpuTest {};

TEST_F(SphereRender, WhiteFurnaceWithinFivePercent) {
    // A constant environment: every prefiltered lookup is exact whatever its direction, so what
    // is left is the renderer's LUT lookup, Fresnel and energy compensation against the exact
    // BRDF; both shadings within 5 % in every band (3.7 % measured: the seed's roughness-aware
    // Schlick at grazing).
    report::RenderReportOptions o;
    o.imageSize = 64;
    o.pixelsPerBand = 200;
    report::SphereMeasurement m = report::measureSphereBands(
        device(), pool(), baker(), bake::reference::constantLatLong(256, glm::vec3(1.0f)), "furnace", o);
    ASSERT_EQ(m.bands.size(), o.roughnesses.size() * o.metallics.size() * 2);
    for (const auto& b : m.bands) {
        printBands("furnace", b);
        for (int k = 0; k < report::kNdotVBands; ++k) {
            ASSERT_GT(b.pixels[k], 10) << "band " << k;
            EXPECT_NEAR(b.error[k], 0.0, 0.05) << (b.seedShading ? "seed" : "default") << " metallic " << b.metallic
                                               << " roughness " << b.roughness << " band " << k;
        }
    }
}

class SphereBands : public GpuTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(SphereBands, DefaultCloserToTheReferenceThanTheSeed) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    const std::string name = GetParam();
    auto path = name == "StinsonBeach.hdr" ? assets / "usd/openusd/testUsdImagingGLMaterialXvsNative" / name
                                           : assets / "hdri" / name;
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
    auto img = image::loadLatLong(path);
    LatLong env{std::uint32_t(img.image.width), std::uint32_t(img.image.height), std::move(img.image.pixels)};
    report::RenderReportOptions o;
    o.imageSize = 64;
    o.pixelsPerBand = 200;
    report::SphereMeasurement m = report::measureSphereBands(device(), pool(), baker(), env, name, o);
    double seedWorst = 0, defaultWorst = 0;
    for (const auto& b : m.bands) {
        printBands(name, b);
        for (int k = 0; k < report::kNdotVBands; ++k) {
            EXPECT_GT(b.pixels[k], 10) << "band " << k;
            EXPECT_TRUE(std::isfinite(b.error[k]));
        }
        (b.seedShading ? seedWorst : defaultWorst) = std::max(b.seedShading ? seedWorst : defaultWorst, b.worst);
        if (b.seedShading) continue;
        const std::string what =
            name + " metallic " + std::to_string(b.metallic) + " roughness " + std::to_string(b.roughness);
        // Measured on lavapipe (README "Renderer accuracy"): dielectrics at roughness >= 0.6 meet
        // issue 22's 10 % in every band (8.5 % worst); rough (0.9) metal, the split sum's worst
        // case (seed: up to 81 %), stays within 25 % (23.9 %) with the dominant direction.
        // Roughness-0.6 metal (up to 41 %) and grazing roughness 0.3 (up to 26 %) are open.
        if (b.metallic < 0.5 && b.roughness >= 0.6) EXPECT_LT(b.worst, 0.10) << what;
        if (b.metallic > 0.5 && b.roughness >= 0.9) EXPECT_LT(b.worst, 0.25) << what;
    }
    std::printf("%s: worst band, seed %.1f %%, default %.1f %%; reference %.1f s over %zu texels\n", name.c_str(),
                100 * seedWorst, 100 * defaultWorst, m.referenceSeconds, m.referenceTexels);
    EXPECT_LT(defaultWorst, seedWorst);  // over every material of this environment
    EXPECT_GT(seedWorst, 0.10);          // the loss issue 22 measured: the reference sees it
}

INSTANTIATE_TEST_SUITE_P(SharedHdrs, SphereBands,
                         ::testing::Values("studio_small_03_1k.hdr", "potsdamer_platz_1k.hdr", "rooitou_park_1k.hdr",
                                           "venice_sunset_1k.hdr", "dikhololo_night_1k.hdr", "StinsonBeach.hdr"),
                         [](const auto& info) {
                             std::string s = info.param;
                             return s.substr(0, s.find('.'));
                         });

}  // namespace
}  // namespace heliograph::test
