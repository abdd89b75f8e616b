// The four passes against closed forms: a constant environment, a direction-coded one, rotation,
// and the cube's byte-for-byte determinism.
#include "stages/bake/cube_math.h"
#include "stages/bake/host_cube.h"
#include "stages/bake/reference.h"
#include "tests/stages/bake/bake_test.h"

#include <cmath>
#include <cstring>

namespace heliograph::test {
namespace {

using namespace bake::reference;

using bake::BakeSettings;

BakeSettings smallSettings() { return smallBakeSettings(); }

class BakePasses : public BakeTest {};

// L = 1 everywhere: E/pi = 1 and every prefiltered mip = 1 (the weights are normalised), for
// both the default method and the seed's.
TEST_F(BakePasses, ConstantEnvironmentGivesItsRadianceEverywhere) {
    LatLong l = constantLatLong(256, glm::vec3(1.0f));
    for (BakeSettings s : {smallSettings(), BakeSettings::seed()}) {
        s.cubeSize = 64;
        s.irradianceSize = 16;
        auto r = bakeImage(l, s);
        const Environment& env = *r.environment;
        for (const auto* tex : {env.env_cube.get(), env.irradiance.get(), env.prefiltered.get()}) {
            bake::HostTexture h = baker().readback(*tex);
            for (std::uint32_t m = 0; m < h.mips; ++m) {
                double worst = 0;
                for (std::size_t i = 0; i < h.levels[m].size(); i += 4)
                    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(h.levels[m][i + c] - 1.0));
                EXPECT_LT(worst, 2e-3) << s.preset << " mip " << m << " of a " << h.width << " cube";
            }
        }
        EXPECT_EQ(env.prefiltered_mip_count, 5u);  // 64 -> 4 (at least 5 levels, as the seed says)
    }
}

// OpenUSD's testImage convention: +X green, +Z magenta, -X yellow, -Z red, +Y cyan, -Y blue.
glm::vec3 axisColour(const glm::dvec3& d) {
    glm::dvec3 a = glm::abs(d);
    if (a.x >= a.y && a.x >= a.z) return d.x > 0 ? glm::vec3(0, 1, 0) : glm::vec3(1, 1, 0);
    if (a.y >= a.z) return d.y > 0 ? glm::vec3(0, 1, 1) : glm::vec3(0, 0, 1);
    return d.z > 0 ? glm::vec3(1, 0, 1) : glm::vec3(1, 0, 0);
}

LatLong directionCoded(std::uint32_t width) {
    LatLong l = constantLatLong(width, glm::vec3(0));
    for (std::uint32_t y = 0; y < l.height; ++y)
        for (std::uint32_t x = 0; x < l.width; ++x) {
            glm::vec3 c = axisColour(bake::latLongToDirection((x + 0.5) / l.width, (y + 0.5) / l.height));
            float* p = &l.rgba[(std::size_t(y) * l.width + x) * 4];
            p[0] = c.r, p[1] = c.g, p[2] = c.b;
        }
    return l;
}

TEST_F(BakePasses, EachCubeFaceCentreReadsItsAxisColourUnderTheUsdLatLongConvention) {
    auto r = bakeImage(directionCoded(512), smallSettings());
    bake::HostTexture cube = baker().readback(*r.environment->env_cube);
    const glm::vec3 expected[6] = {{0, 1, 0}, {1, 1, 0}, {0, 1, 1}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0}};
    for (std::uint32_t face = 0; face < 6; ++face) {
        const float* p = cube.texel(0, face, 32, 32);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], expected[face][c], 1e-4) << "face " << face << " channel " << c;
        // The C++ mirror of the face mapping agrees with the shader's.
        glm::dvec3 d = bake::cubeDirection(face, 32.5 / 64, 32.5 / 64);
        EXPECT_EQ(axisColour(d), expected[face]);
    }
}

TEST_F(BakePasses, RotatingTheInputEqualsRotatingTheResult) {
    BakeSettings s = smallSettings();
    s.rotateDegrees = 90.0f;
    auto r = bakeImage(directionCoded(512), s);
    bake::HostTexture cube = baker().readback(*r.environment->env_cube);
    // +90 degrees about +Y moves +Z (magenta) to +X and +X (green) to -Z.
    for (auto [face, from] : {std::pair{0u, glm::dvec3(0, 0, 1)}, std::pair{5u, glm::dvec3(1, 0, 0)},
                              std::pair{2u, glm::dvec3(0, 1, 0)}}) {
        glm::vec3 want = axisColour(from);
        const float* p = cube.texel(0, face, 32, 32);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], want[c], 1e-4) << "face " << face;
        EXPECT_EQ(axisColour(bake::rotateAboutUp(from, 90.0)), axisColour(bake::cubeDirection(face, 0.5, 0.5)));
    }
}

TEST_F(BakePasses, BakesAreBitIdenticalRunToRun) {
    LatLong l = sunLatLong(256, glm::normalize(glm::dvec3(0.3, 0.6, 0.5)), 2.0, 500.0, 0.5);
    auto a = bakeImage(l, smallSettings());
    auto b = bakeImage(l, smallSettings());
    for (auto member : {&Environment::env_cube, &Environment::irradiance, &Environment::prefiltered,
                        &Environment::brdf_lut}) {
        bake::HostTexture ha = baker().readback(*((*a.environment).*member));
        bake::HostTexture hb = baker().readback(*((*b.environment).*member));
        ASSERT_EQ(ha.levels.size(), hb.levels.size());
        for (std::size_t m = 0; m < ha.levels.size(); ++m)
            EXPECT_EQ(0, std::memcmp(ha.levels[m].data(), hb.levels[m].data(), ha.levels[m].size() * sizeof(float)));
    }
}

// A 1e5 sun exceeds half-float range: every product stays finite (the bake works in fp32).
TEST_F(BakePasses, BrightSunLeavesNoNanOrInfAnywhere) {
    LatLong l = sunLatLong(512, glm::normalize(glm::dvec3(-0.2, 0.7, 0.4)), 4.0, 1e5, 0.2);
    auto r = bakeImage(l, smallSettings());
    for (const auto* tex : {r.environment->env_cube.get(), r.environment->irradiance.get(),
                            r.environment->prefiltered.get()}) {
        std::uint64_t bad = 0;
        float m = bake::maxValue(baker().readback(*tex), &bad);
        EXPECT_EQ(bad, 0u);
        EXPECT_GT(m, 0.0f);
    }
    EXPECT_GT(bake::maxValue(baker().readback(*r.environment->env_cube)), 65504.0f);
}

}  // namespace
}  // namespace heliograph::test
