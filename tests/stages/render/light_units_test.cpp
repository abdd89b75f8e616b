// UsdLux units in the light uniforms, against their closed forms: a SphereLight gives the
// irradiance of a sphere of radiance L and radius r (L pi r^2 / d^2, the shader divides by d^2),
// a DistantLight of angular diameter theta L pi sin^2(theta / 2); with inputs:normalize the area
// is divided out (Storm's HdStLight reading), so the light's size leaves its power unchanged.
#include <gtest/gtest.h>

#include <cmath>

#include "stages/render/frame_data.h"

using namespace heliograph;

namespace {
scene::Light sphere(float radius, bool normalize) {
    scene::Light l;
    l.type = scene::LightType::Sphere;
    l.intensity = 5.0f;
    l.radius = radius;
    l.normalize = normalize;
    return l;
}

float emitted(const scene::Light& l) {
    render::RenderSettings s;
    s.keyLight = false;
    render::LightSetup setup = render::buildLights({l}, s, glm::dvec3(0, 1, 0));
    EXPECT_EQ(setup.uniforms.count.x, 1);
    return setup.uniforms.lights[0].color.r;
}
}  // namespace

TEST(LightUnits, SphereLightRadianceTimesItsDiscUnlessNormalized) {
    EXPECT_NEAR(emitted(sphere(25.0f, false)), 5.0 * M_PI * 625.0, 1e-2);
    EXPECT_NEAR(emitted(sphere(25.0f, true)), 5.0, 1e-6);
    EXPECT_NEAR(emitted(sphere(0.5f, true)), emitted(sphere(25.0f, true)), 1e-6);  // size-independent
}

TEST(LightUnits, DistantLightRadianceTimesItsProjectedSolidAngleUnlessNormalized) {
    scene::Light l;
    l.type = scene::LightType::Distant;
    l.intensity = 50000.0f;
    l.angle = 0.53f;
    const double half = 0.53 * M_PI / 360.0;
    EXPECT_NEAR(emitted(l), 50000.0 * M_PI * std::sin(half) * std::sin(half), 1e-4);
    l.normalize = true;
    EXPECT_NEAR(emitted(l), 50000.0, 1e-2);
}
