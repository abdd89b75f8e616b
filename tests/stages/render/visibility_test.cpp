// The visibility-buffer main pass (visibility_pass.h) against the forward pass it replaces: the
// same scenes through both give the same image up to where the two legitimately differ (which
// of a pixel's adjacent triangles the shading point is interpolated from, and textureGrad's
// footprint for the hardware's derivatives), and the renderer says which pass ran and why.
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

#include "tests/stages/render/render_fixture.h"
#include "tests/support/test_paths.h"

namespace heliograph::test {
namespace {

// A 64^2 sRGB checkerboard with alpha 0 in alternate 8 x 8 squares: texture LOD, the cutout.
scene::TextureRef checker(const std::filesystem::path& dir, bool alphaHoles) {
    const int n = 64;
    std::vector<std::uint8_t> px(std::size_t(n) * n * 4, 255);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            std::uint8_t* p = &px[(std::size_t(y) * n + x) * 4];
            const bool odd = ((x / 8) + (y / 8)) % 2;
            p[0] = odd ? 40 : 230, p[1] = odd ? 90 : 200, p[2] = odd ? 200 : 60;
            if (alphaHoles && odd) p[3] = 0;
        }
    auto path = dir / (alphaHoles ? "vis_checker_alpha.png" : "vis_checker.png");
    image::writePng(path, px, n, n, 4);
    scene::TextureRef t;
    t.path = path.string();
    t.srgb = true;
    return t;
}

struct Difference {
    double mean = 0;       // mean |a - b| over channels, linear
    double outliers = 0;   // fraction of pixels with a channel off by more than 2 % (+ 0.002)
};

Difference compare(const render::RenderedFrame& a, const render::RenderedFrame& b) {
    Difference d;
    const std::size_t pixels = std::size_t(a.width) * a.height;
    for (std::size_t i = 0; i < pixels; ++i) {
        bool off = false;
        for (int c = 0; c < 4; ++c) {
            const double x = a.linearRgba[i * 4 + c], y = b.linearRgba[i * 4 + c];
            d.mean += std::abs(x - y);
            off = off || std::abs(x - y) > 0.02 * std::max(std::abs(x), std::abs(y)) + 0.002;
        }
        d.outliers += off ? 1.0 : 0.0;
    }
    d.mean /= double(pixels * 4);
    d.outliers /= double(pixels);
    return d;
}

class Visibility : public Render {
protected:
    // The scene through both passes; checks the visibility pass ran and agrees with forward.
    void expectSameImage(const scene::Scene& scene, RenderSettings s, const EnvironmentPtr& env,
                         const std::string& name) {
        render::TurntableRenderer vis(device(), pool());
        vis.setScene(scene, s);
        auto a = vis.renderFrame(1, s, env);
        EXPECT_TRUE(vis.warnings().empty()) << name << ": " << vis.warnings().front();
        auto again = vis.renderFrame(1, s, env);
        EXPECT_EQ(vis.mainPass(s).pass, render::MainPass::Visibility) << name;
        EXPECT_EQ(a.srgba8, again.srgba8) << name << ": not deterministic";
        s.visibilityBuffer = false;
        render::TurntableRenderer forward(device(), pool());
        forward.setScene(scene, s);
        auto b = forward.renderFrame(1, s, env);
        EXPECT_EQ(forward.mainPass(s).pass, render::MainPass::Forward) << name;
        savePng(a, "visibility_" + name + ".png");
        savePng(b, "forward_" + name + ".png");
        const Difference d = compare(a, b);
        std::cout << name << ": mean |visibility - forward| " << d.mean << ", pixels off by > 2 %: "
                  << d.outliers * 100 << " %\n";
        EXPECT_LT(d.mean, 2e-3) << name;
        EXPECT_LT(d.outliers, 0.01) << name;
    }
};

TEST_F(Visibility, ConstantAmbientSceneWithShadowsMatchesTheForwardPass) {
    RenderSettings s = smallSettings(128);
    s.keyLight = true;
    s.shadows = true;
    expectSameImage(goldenScene(), s, nullptr, "ambient");
}

TEST_F(Visibility, ImageBasedLightingAndEnvironmentBackgroundMatchTheForwardPass) {
    auto env = bake(latLongFrom(64, [](const glm::dvec3& d) {
        return glm::vec3(0.2f) + glm::vec3(1.5f, 1.2f, 0.8f) * float(std::max(0.0, d.y));
    }));
    scene::Scene scene;
    scene.sourcePath = "gold.usda";
    addObject(scene, torusCage(24, 12, 1.0f, 0.35f), gold());
    RenderSettings s = smallSettings(128);
    s.background = RenderSettings::Background::Environment;
    s.complexity = 2;
    s.keyLight = true;
    expectSameImage(scene, s, env, "ibl");
}

TEST_F(Visibility, TexturedMaskedDoubleSidedAndMirroredDrawsMatchTheForwardPass) {
    scene::Scene scene;
    scene.sourcePath = "cards.usda";
    const auto dir = scratchDir();  // (each scratchDir() call empties the directory)
    scene::Material ground = lambertWhite();
    ground.baseColorTexture = checker(dir, false);
    // A ground plane tilted away from the camera: the checker's mip level changes across it.
    addObject(scene, planeMesh(3.0f), ground);
    scene::Material card;
    card.baseColorTexture = checker(dir, true);
    card.alphaMode = scene::AlphaMode::Mask;
    card.alphaCutoff = 0.5f;
    card.doubleSided = true;
    card.roughnessFactor = 0.6f;
    // Stood up and turned so the camera sees its back face.
    addObject(scene, planeMesh(0.8f), card,
              glm::rotate(glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0.9, 0)), glm::radians(100.0),
                          glm::dvec3(0, 0, 1)));
    scene::Material red;
    red.baseColorFactor = glm::vec4(0.8f, 0.1f, 0.1f, 1.0f);
    addObject(scene, boxMesh(glm::vec3(0.3f)), red,
              glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(1.2, 0.3, 0.5)), glm::dvec3(-1, 1, 1)));
    RenderSettings s = smallSettings(160);
    s.keyLight = true;
    s.shadows = true;
    expectSameImage(scene, s, nullptr, "cards");
}

TEST_F(Visibility, BlendedMaterialsAndTheSettingSendTheSceneForward) {
    scene::Material glass = lambertWhite();
    glass.alphaMode = scene::AlphaMode::Blend;
    glass.baseColorFactor.a = 0.5f;
    RenderSettings s = smallSettings(32);
    render::TurntableRenderer r(device(), pool());
    r.setScene(sphereScene(glass), s);
    r.renderFrame(0, s, nullptr);
    EXPECT_EQ(render::describe(r.mainPass(s)), "forward (the scene has alpha-blended materials)");
    s.visibilityBuffer = false;
    r.setScene(sphereScene(lambertWhite()), s);
    r.renderFrame(0, s, nullptr);
    EXPECT_EQ(render::describe(r.mainPass(s)), "forward (the visibility buffer is off)");
    s.visibilityBuffer = true;
    r.setScene(sphereScene(lambertWhite()), s);
    r.renderFrame(0, s, nullptr);
    EXPECT_EQ(r.mainPass(s).pass, render::MainPass::Visibility);
    EXPECT_EQ(render::describe(r.mainPass(s)), "visibility");
}

}  // namespace
}  // namespace heliograph::test
