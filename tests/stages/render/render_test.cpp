// The renderer against closed forms and the seed's requirements: the furnace, a mirror sphere,
// the gold sphere in the studio, IBL never shadowed, the seamless turntable, at most 4 sets, the
// no-environment golden image, transparent backgrounds, mirrored transforms and needs().
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "formats/image/image_writers.h"
#include "formats/image/latlong_loader.h"
#include "pipeline/core/hash.h"
#include "stages/bake/host_cube.h"
#include "stages/render/turntable.h"
#include "stages/render/view_setup.h"
#include "tests/stages/render/render_fixture.h"
#include "tests/support/test_paths.h"

namespace heliograph::test {
namespace {

// White furnace: a Lambertian sphere (F0 = 0) under constant radiance L reads L: irradiance
// stores E / pi = L, times albedo 1; the specular term is F = 0 times A plus B(NoV~1, r=1) ~ 3e-5.
TEST_F(Render, WhiteLambertianSphereInAFurnaceReadsTheEnvironmentRadiance) {
    const float L = 0.5f;
    auto env = bake(constantLatLong(128, glm::vec3(L)));
    auto f = renderOne(sphereScene(lambertWhite()), smallSettings(64), env);
    double worst = 0;
    for (std::uint32_t y = 24; y < 40; ++y)
        for (std::uint32_t x = 24; x < 40; ++x) {
            glm::vec4 p = pixel(f, x, y);
            for (int c = 0; c < 3; ++c) worst = std::max(worst, double(std::abs(p[c] - L) / L));
            EXPECT_EQ(p.a, 1.0f);
        }
    EXPECT_LT(worst, 0.01);
}

// A roughness-0 metal with F0 = 1 is a mirror: F = 1, the LUT at r = 0 gives A + B = 1, so each
// pixel is the prefiltered mip 0 (the environment itself) in the reflected direction. The
// reference traces the pixel centre's ray to the exact sphere; tolerance 0.02 (of values
// 0.1..0.9) covers the 64x32 tessellation (interpolated normals tilt by up to ~0.5 deg), the 4
// MSAA samples spread over the pixel (the reflected direction changes by ~2 deg per pixel near
// the middle of the disc at this size) and the bilinear cube filter.
TEST_F(Render, RoughnessZeroMetalSphereMirrorsTheEnvironment) {
    auto coded = [](const glm::dvec3& d) { return glm::vec3(0.5 + 0.4 * d.x, 0.5 + 0.4 * d.y, 0.5 + 0.4 * d.z); };
    auto env = bake(latLongFrom(256, coded));
    scene::Material mirror;
    mirror.baseColorFactor = glm::vec4(1.0f);
    mirror.metallicFactor = 1.0f;
    mirror.roughnessFactor = 0.0f;
    scene::Scene scene = sphereScene(mirror);
    RenderSettings s = smallSettings(96);
    auto f = renderOne(scene, s, env);
    savePng(f, "mirror.png");

    bake::HostTexture pre = baker().readback(*env->prefiltered);
    const PixelRays rays(scene, s);
    double worst = 0;
    int tested = 0;
    for (std::uint32_t y = 0; y < s.height; ++y)
        for (std::uint32_t x = 0; x < s.width; ++x) {
            auto [o, d] = rays(x, y);
            double bq = glm::dot(o, d), c = glm::dot(o, o) - 1.0, disc = bq * bq - c;
            if (disc <= 0) continue;
            glm::dvec3 n = glm::normalize(o + d * (-bq - std::sqrt(disc)));
            if (glm::dot(n, -d) < 0.5) continue;  // stay off the silhouette, where R sweeps fast
            glm::dvec3 expected = bake::sampleCube(pre, 0, glm::reflect(d, n));
            glm::vec4 p = pixel(f, x, y);
            for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(double(p[k]) - expected[k]));
            ++tested;
        }
    EXPECT_GT(tested, 1000);
    EXPECT_LT(worst, 0.02);
}

// The seed's gold sphere in the studio: gold hue, and its top reflects the brighter upper
// hemisphere of the studio.
TEST_F(Render, GoldSphereInTheStudioLooksGoldAndReflectsTheBrighterTop) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    auto hdr = assets / "hdri" / "studio_small_03_1k.hdr";
    if (!std::filesystem::exists(hdr)) GTEST_SKIP() << hdr << " is absent";
    auto img = image::loadLatLong(hdr);
    bake::BakeSettings bs = smallBake();
    bs.cubeSize = 128;
    auto env = baker()
                   .bakeLatLong(img.image.pixels.data(), img.image.width, img.image.height, bs, lut(), hdr.string())
                   .environment;
    scene::Material gold;
    gold.baseColorFactor = glm::vec4(1.0f, 0.766f, 0.336f, 1.0f);
    gold.metallicFactor = 1.0f;
    gold.roughnessFactor = 0.3f;
    RenderSettings s = smallSettings(128);
    s.background = RenderSettings::Background::Environment;
    auto f = renderOne(sphereScene(gold), s, env);
    savePng(f, "gold.png");
    // Sphere pixels: inside the central disc (radius well inside the silhouette).
    glm::dvec3 sum(0.0);
    double top = 0, bottom = 0;
    int nTop = 0, nBottom = 0, n = 0;
    for (std::uint32_t y = 0; y < s.height; ++y)
        for (std::uint32_t x = 0; x < s.width; ++x) {
            double dx = x + 0.5 - 64, dy = y + 0.5 - 64;
            if (dx * dx + dy * dy > 35.0 * 35.0) continue;
            glm::dvec3 c(pixel(f, x, y));
            sum += c;
            ++n;
            if (dy < -17.5) top += luminance(c), ++nTop;
            if (dy > 17.5) bottom += luminance(c), ++nBottom;
        }
    glm::dvec3 mean = sum / double(n);
    EXPECT_GT(mean.r, mean.g);
    EXPECT_GT(mean.g, mean.b);
    EXPECT_GT(mean.b / mean.r, 0.15);  // gold, not a saturated orange
    EXPECT_GT(top / nTop, bottom / nBottom);
}

scene::Scene shadowScene() {
    scene::Scene s;
    s.sourcePath = "shadow.usda";
    addObject(s, planeMesh(3.0f), lambertWhite());
    addObject(s, boxMesh(glm::vec3(0.5f)), lambertWhite(), glm::translate(glm::dmat4(1.0), glm::dvec3(0, 1.2, 0)));
    return s;
}

// The seed's regression: the shadow factor must multiply direct light only.
TEST_F(Render, ShadowsDarkenDirectLightOnlyNeverTheIbl) {
    auto env = bake(constantLatLong(128, glm::vec3(0.4f)));
    scene::Scene scene = shadowScene();
    RenderSettings s = smallSettings(128);
    s.keyLight = false;
    s.shadows = true;
    auto iblShadowed = renderOne(scene, s, env);
    s.shadows = false;
    auto iblUnshadowed = renderOne(scene, s, env);
    // Key light off: nothing to shadow, so the shadow pass cannot change a single value.
    EXPECT_EQ(iblShadowed.linearRgba, iblUnshadowed.linearRgba);

    s.keyLight = true;
    auto lit = renderOne(scene, s, env);  // shadows off
    s.shadows = true;
    auto shadowed = renderOne(scene, s, env);
    savePng(shadowed, "shadowed.png");
    savePng(iblShadowed, "ibl_only.png");
    int shadowPixels = 0;
    double worstIblLoss = 0;
    for (std::size_t i = 0; i < lit.linearRgba.size(); i += 4) {
        float on = shadowed.linearRgba[i + 1], off = lit.linearRgba[i + 1], ibl = iblShadowed.linearRgba[i + 1];
        EXPECT_GE(on, ibl * 0.999f) << "pixel " << i / 4 << ": shadowed below the IBL-only level";
        if (off - on > 0.5f * (off - ibl) && off - ibl > 0.05f) {
            // Deep in the key light's shadow: the IBL is all that remains, and all of it does.
            ++shadowPixels;
            EXPECT_LT(on, off);
            worstIblLoss = std::max(worstIblLoss, double(ibl - on) / ibl);
        }
    }
    EXPECT_GT(shadowPixels, 100);
    EXPECT_LT(worstIblLoss, 0.02);
}

scene::Scene asymmetricScene() {
    scene::Scene s;
    s.sourcePath = "turntable.usda";
    scene::Material red = lambertWhite();
    red.baseColorFactor = glm::vec4(0.8f, 0.1f, 0.1f, 1.0f);
    addObject(s, boxMesh(glm::vec3(0.4f, 0.8f, 0.2f)), red, glm::translate(glm::dmat4(1.0), glm::dvec3(0.6, 0, 0)));
    addObject(s, sphereMesh(0.5f, 32, 16), lambertWhite(), glm::translate(glm::dmat4(1.0), glm::dvec3(-0.5, 0, 0.3)));
    return s;
}

TEST_F(Render, TurntableFrameNEqualsFrameZeroAndHalfWayDiffers) {
    scene::Scene scene = asymmetricScene();
    for (auto spin : {RenderSettings::Spin::Object, RenderSettings::Spin::Camera, RenderSettings::Spin::Environment}) {
        RenderSettings s = smallSettings(64);
        s.keyLight = true;
        s.spin = spin;
        s.frames = 6;
        auto env = spin == RenderSettings::Spin::Environment
                       ? bake(latLongFrom(128, [](const glm::dvec3& d) { return glm::vec3(d.x > 0 ? 1.0f : 0.1f); }))
                       : nullptr;
        render::TurntableRenderer r(device(), pool());
        r.setScene(scene, s);
        auto f0 = r.renderFrame(0, s, env);
        auto f3 = r.renderFrame(3, s, env);
        auto f6 = r.renderFrame(6, s, env);
        EXPECT_EQ(f0.srgba8, f6.srgba8) << "spin " << int(spin);
        EXPECT_NE(f0.srgba8, f3.srgba8) << "spin " << int(spin);
    }
}

TEST_F(Render, EveryPipelineLayoutUsesAtMostFourDescriptorSets) {
    render::TurntableRenderer r(device(), pool());
    auto counts = r.pipelineLayoutSetCounts();
    ASSERT_FALSE(counts.empty());
    for (auto c : counts) EXPECT_LE(c, 4u);
    EXPECT_EQ(counts.front(), 4u);  // the PBR layout: frame, draw, lights, material + shadow + IBL
}

// No environment wired: the old constant-ambient image, byte for byte. The golden value was
// produced by this renderer on lavapipe (llvmpipe, LLVM 15.0.6, Mesa 22.3.6); if any change to
// the IBL path (or anything else) alters the no-environment image, this fails. On another
// device the rasteriser may differ by an LSB: the test then only checks determinism. The hash
// is the forward pass's; the visibility-buffer pass (the default where it can run) is held to
// this forward image instead (visibility_test.cpp), to rounding.
TEST_F(Render, NoEnvironmentImageMatchesTheGoldenHash) {
    RenderSettings s = smallSettings(64);
    s.keyLight = true;
    s.shadows = true;
    s.visibilityBuffer = false;
    auto a = renderOne(goldenScene(), s, nullptr);
    auto b = renderOne(goldenScene(), s, nullptr);
    ASSERT_EQ(a.srgba8, b.srgba8) << "not deterministic run to run";
    auto path = scratchDir() / "golden.png";
    image::writePng(path, a.srgba8, int(a.width), int(a.height), 4);
    // The displayed bytes themselves, not the PNG file: the encoder's settings are not the image.
    // (Recorded when the PNG hash 8dbc4771dde0cc27b557f55912e6671c still held.)
    const std::string hash = hashBytes(a.srgba8);
    if (device()->info().name.find("llvmpipe") == std::string::npos)
        GTEST_SKIP() << "golden recorded on lavapipe; this device gives " << hash;
    EXPECT_EQ(hash, "86261683e5b8ade004e73740427beab4") << "the no-environment image changed (" << path << ")";
}

TEST_F(Render, TransparentBackgroundKeepsAlphaZeroAroundTheObject) {
    RenderSettings s = smallSettings(64);
    s.background = RenderSettings::Background::Transparent;
    s.keyLight = true;
    auto f = renderOne(sphereScene(lambertWhite()), s, nullptr);
    for (auto [x, y] : {std::pair{0u, 0u}, {63u, 0u}, {0u, 63u}, {63u, 63u}, {2u, 32u}}) {
        EXPECT_EQ(f.srgba8[(y * 64 + x) * 4 + 3], 0) << x << "," << y;
        EXPECT_EQ(pixel(f, x, y).a, 0.0f);
    }
    EXPECT_EQ(f.srgba8[(32 * 64 + 32) * 4 + 3], 255);
}

// A mirroring transform (negative determinant) must flip the winding: the mirrored sphere
// shows its outside, not its inside through culled front faces.
TEST_F(Render, NegativeDeterminantTransformsFlipTheWinding) {
    RenderSettings s = smallSettings(64);
    s.keyLight = true;
    auto plain = renderOne(sphereScene(lambertWhite()), s, nullptr);
    scene::Scene mirrored = sphereScene(lambertWhite());
    mirrored.instances[0].worldTransform = glm::scale(glm::dmat4(1.0), glm::dvec3(-1, 1, 1));
    auto flipped = renderOne(mirrored, s, nullptr);
    double worst = 0;
    for (std::size_t i = 0; i < plain.linearRgba.size(); ++i)
        worst = std::max(worst, double(std::abs(plain.linearRgba[i] - flipped.linearRgba[i])));
    EXPECT_LT(worst, 0.02);  // the same sphere, up to the mirrored tessellation
}

TEST(RenderPlan, ReportsWhatTheSceneNeeds) {
    scene::Scene s = sphereScene(lambertWhite());
    RenderSettings settings;
    auto plan = render::needs(s, settings);
    EXPECT_FALSE(plan.textures);
    EXPECT_FALSE(plan.normalMaps);
    EXPECT_TRUE(plan.irradiance);
    EXPECT_TRUE(plan.directLights);
    EXPECT_TRUE(plan.shadowPass);
    EXPECT_EQ(plan.meshes, 1u);

    s.materials[0].metallicFactor = 1.0f;
    s.materials[0].normalTexture.path = "n.png";
    settings.keyLight = false;
    plan = render::needs(s, settings);
    EXPECT_FALSE(plan.irradiance);  // fully metallic: the irradiance cube is never read
    EXPECT_TRUE(plan.textures);
    EXPECT_TRUE(plan.normalMaps);
    EXPECT_FALSE(plan.directLights);
    EXPECT_FALSE(plan.shadowPass);
}

}  // namespace
}  // namespace heliograph::test
