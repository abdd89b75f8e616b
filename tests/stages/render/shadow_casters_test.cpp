// Coarse shadow casters (stages/render/shadow_casters.h): the sag estimate against the sagitta's
// closed form, the choice of level, and the shadow itself against the one the rendered mesh casts.
#include <glm/gtc/matrix_transform.hpp>

#include "stages/render/shadow_casters.h"
#include "tests/stages/render/render_fixture.h"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace heliograph::test {
namespace {

// A band of a cylinder of radius R, n facets around, with the exact (radial) normals; short
// (height R / 1000) so its diagonal edges are as long as its chords.
scene::TriangleMesh cylinderBand(double radius, int n) {
    scene::TriangleMesh m;
    const double h = radius / 1000.0;
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * std::numbers::pi * i / n;
        for (double y : {0.0, h}) {
            m.positions.push_back(glm::vec3(radius * std::cos(a), y, radius * std::sin(a)));
            m.normals.push_back(glm::vec3(std::cos(a), 0.0, std::sin(a)));
        }
    }
    for (int i = 0; i < n; ++i) {
        const std::uint32_t a = 2 * i, b = 2 * ((i + 1) % n);
        for (std::uint32_t v : {a, b, a + 1, b, b + 1, a + 1}) m.indices.push_back(v);
    }
    return m;
}

TEST(MaxFacetSag, MatchesTheSagittaOfACircle) {
    for (int n : {16, 64, 256}) {
        const double r = 2.5, exact = r * (1.0 - std::cos(std::numbers::pi / n));
        EXPECT_NEAR(render::maxFacetSag(cylinderBand(r, n)), exact, 0.01 * exact) << n;
    }
    scene::TriangleMesh flat = cylinderBand(1.0, 8);
    for (auto& n : flat.normals) n = glm::vec3(0, 0, 1);  // one normal everywhere: no curvature seen
    EXPECT_EQ(render::maxFacetSag(flat), 0.0);
    flat.normals.pop_back();  // normals that do not match the vertices: nothing can be claimed
    EXPECT_EQ(render::maxFacetSag(flat), HUGE_VAL);
}

TEST(CoarserShadowCaster, TakesTheCoarsestLevelWithinTheTolerance) {
    const scene::Mesh cage = torusCage(24, 12, 1.0f, 0.35f);
    const double sag1 = render::maxFacetSag(subdivide::refineMesh(cage, 1));
    const double sag2 = render::maxFacetSag(subdivide::refineMesh(cage, 2));
    ASSERT_LT(sag2, sag1);
    auto one = render::coarserShadowCaster(cage, 3, 1.01 * sag1, {});
    ASSERT_TRUE(one.has_value());
    EXPECT_EQ(one->indices.size(), subdivide::refineMesh(cage, 1).indices.size());
    auto two = render::coarserShadowCaster(cage, 3, 0.5 * (sag1 + sag2), {});
    ASSERT_TRUE(two.has_value());
    EXPECT_EQ(two->indices.size(), subdivide::refineMesh(cage, 2).indices.size());
    EXPECT_FALSE(render::coarserShadowCaster(cage, 3, 0.5 * sag2, {}).has_value()) << "nothing coarser is close";
    EXPECT_FALSE(render::coarserShadowCaster(cage, 1, 1.0, {}).has_value()) << "level 0 is the cage, off the surface";
    scene::Mesh flat = cage;
    flat.subdivision.scheme = scene::SubdivisionScheme::None;
    EXPECT_FALSE(render::coarserShadowCaster(flat, 3, 1.0, {}).has_value()) << "not subdivided";
}

// The torus's shadow on a ground plane from the key light: coarse casters against the rendered
// mesh's own, pixel by pixel.
class ShadowCasters : public Render {
protected:
    render::RenderedFrame shadowOnGround(bool coarse, bool shadows) {
        scene::Scene s;
        s.sourcePath = "torus.usda";
        addObject(s, planeMesh(3.0f), lambertWhite(), glm::translate(glm::dmat4(1.0), glm::dvec3(0, -0.8, 0)));
        addObject(s, torusCage(24, 12, 1.0f, 0.35f), lambertWhite(),
                  glm::rotate(glm::dmat4(1.0), 0.6, glm::dvec3(1, 0, 0)));
        RenderSettings r = smallSettings(160);
        r.keyLight = true;
        r.shadows = shadows;
        r.complexity = 3;
        r.coarseShadowCasters = coarse;
        return renderOne(s, r, nullptr);
    }
};

TEST_F(ShadowCasters, CoarseCastersCastTheRenderedMeshsShadow) {
    // The scene does take the coarse path: within a quarter texel of a 512^2 map, level 1 or 2.
    const double tolerance = render::kShadowCasterTexels * render::shadowTexelWorld(2.2, 512);
    ASSERT_TRUE(render::coarserShadowCaster(torusCage(24, 12, 1.0f, 0.35f), 3, tolerance, {}).has_value());

    const auto lit = shadowOnGround(true, false);
    const auto coarse = shadowOnGround(true, true), full = shadowOnGround(false, true);
    int shadowedCoarse = 0, shadowedFull = 0, disagree = 0;
    for (std::size_t i = 0; i < lit.linearRgba.size(); i += 4) {
        const bool c = coarse.linearRgba[i + 1] < 0.8f * lit.linearRgba[i + 1];
        const bool f = full.linearRgba[i + 1] < 0.8f * lit.linearRgba[i + 1];
        shadowedCoarse += c;
        shadowedFull += f;
        disagree += c != f;
    }
    std::printf("shadowed pixels: coarse casters %d, rendered mesh %d, disagreeing %d\n", shadowedCoarse, shadowedFull,
                disagree);
    ASSERT_GT(shadowedFull, 200) << "the shadow is not in view";
    EXPECT_LE(disagree, shadowedFull / 100) << shadowedCoarse << " against " << shadowedFull;
}

}  // namespace
}  // namespace heliograph::test
