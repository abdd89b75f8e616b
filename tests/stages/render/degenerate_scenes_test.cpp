// Scenes that must not crash the renderer (issue 21): nothing to draw, zero-area triangles,
// non-finite points, ten million triangles, textures of 1x1 and 16k x 16k. Each renders through
// both main passes where both apply, every pixel finite, and says what it left out. Inputs are
// built here, or written as USDA and imported; the usd-wg empty mesh comes from shared assets.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "formats/image/image_writers.h"
#include "pipeline/core/error.h"
#include "stages/import/import_scene.h"
#include "tests/support/test_paths.h"
#include "tests/stages/render/render_fixture.h"

namespace heliograph::test {
namespace {

namespace fs = std::filesystem;

bool allFinite(const render::RenderedFrame& f) {
    for (float v : f.linearRgba)
        if (!std::isfinite(v)) return false;
    return true;
}

// Pixels that are not the flat background.
std::size_t drawnPixels(const render::RenderedFrame& f, const RenderSettings& s) {
    std::size_t n = 0;
    for (std::uint32_t y = 0; y < f.height; ++y)
        for (std::uint32_t x = 0; x < f.width; ++x) n += pixel(f, x, y) != glm::vec4(s.backgroundColor, 1.0f);
    return n;
}

bool anyWarningContains(const std::vector<std::string>& warnings, const std::string& text) {
    for (const auto& w : warnings)
        if (w.find(text) != std::string::npos) return true;
    return false;
}

class DegenerateScenes : public Render {
protected:
    // Frame 0 of `scene` through the visibility buffer and forward; both must agree that the
    // image is what `check` says, and the renderer's warnings go to `warnings`.
    template <typename Check>
    void renderBothWays(const scene::Scene& scene, RenderSettings s, Check check,
                        std::vector<std::string>* warnings = nullptr) {
        for (bool visibility : {true, false}) {
            s.visibilityBuffer = visibility;
            render::TurntableRenderer r(device(), pool());
            r.setScene(scene, s);
            const render::RenderedFrame f = r.renderFrame(0, s, nullptr);
            ASSERT_EQ(f.linearRgba.size(), std::size_t(s.width) * s.height * 4);
            EXPECT_TRUE(allFinite(f)) << (visibility ? "visibility" : "forward");
            check(f, visibility ? "visibility" : "forward");
            if (warnings) *warnings = r.warnings();
        }
    }

    // An imported scene with nothing the renderer draws: no pixel drawn in either pass, and the
    // renderer says why.
    void expectOnlyBackground(const scene::Scene& scene, const RenderSettings& s) {
        std::vector<std::string> warnings;
        renderBothWays(
            scene, s,
            [&](const render::RenderedFrame& f, const char* pass) {
                EXPECT_EQ(drawnPixels(f, s), 0u) << pass;
            },
            &warnings);
        EXPECT_TRUE(anyWarningContains(warnings, "nothing to draw")) << ::testing::PrintToString(warnings);
    }
};

// The usd-wg schema test's empty Mesh: a prim with no points and no faces.
TEST_F(DegenerateScenes, AnEmptyMeshRendersTheBackgroundAndSaysSo) {
    scene::Scene scene;
    scene.sourcePath = "empty.usda";
    scene::Mesh empty;
    empty.name = "/mesh";
    addObject(scene, empty, lambertWhite());
    RenderSettings s = smallSettings(16);
    std::vector<std::string> warnings;
    renderBothWays(
        scene, s,
        [&](const render::RenderedFrame& f, const char* pass) {
            for (std::uint32_t y = 0; y < f.height; ++y)
                for (std::uint32_t x = 0; x < f.width; ++x)
                    ASSERT_EQ(pixel(f, x, y), glm::vec4(s.backgroundColor, 1.0f)) << pass << " " << x << "," << y;
        },
        &warnings);
    EXPECT_TRUE(anyWarningContains(warnings, "nothing to draw")) << ::testing::PrintToString(warnings);
}

// What import leaves of a scene of only Points or BasisCurves (prims it does not draw): no mesh
// at all, a light and a camera.
TEST_F(DegenerateScenes, ASceneWithNoMeshAtAllRendersTheBackground) {
    scene::Scene scene;
    scene.sourcePath = "points.usda";
    scene::Light sun;
    sun.type = scene::LightType::Distant;
    scene.lights.push_back(sun);
    RenderSettings s = smallSettings(16);
    s.keyLight = true;
    renderBothWays(scene, s, [&](const render::RenderedFrame& f, const char* pass) {
        EXPECT_EQ(pixel(f, 8, 8), glm::vec4(s.backgroundColor, 1.0f)) << pass;
    });
}

// The file itself, imported as `heliograph render` does (it crashed VisibilityPass::bind).
TEST_F(DegenerateScenes, TheUsdWgEmptyMeshFileRendersTheBackground) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    const fs::path file = assets / "usd/usd-wg/test_assets/schemaTests/usdGeom/meshes/empty_mesh/empty.usda";
    if (!fs::exists(file)) GTEST_SKIP() << file << " is absent";
    const scene::Scene scene = import::importScene(file);
    expectOnlyBackground(scene, smallSettings(16));
}

// A USD layer of only Points and BasisCurves (gprims the renderer does not draw), imported.
TEST_F(DegenerateScenes, AUsdLayerOfOnlyPointsAndCurvesRendersTheBackground) {
    const fs::path file = scratchDir() / "points_and_curves.usda";
    std::ofstream(file) << R"(#usda 1.0
def Xform "world"
{
    def Points "dots"
    {
        point3f[] points = [(0, 0, 0), (1, 0, 0), (0, 1, 0)]
        float[] widths = [0.1, 0.1, 0.1]
    }
    def BasisCurves "hair"
    {
        uniform token type = "linear"
        int[] curveVertexCounts = [2]
        point3f[] points = [(0, 0, 0), (0, 1, 0)]
    }
}
)";
    const scene::Scene scene = import::importScene(file);
    RenderSettings s = smallSettings(16);
    s.keyLight = true;
    expectOnlyBackground(scene, s);
}

TEST_F(DegenerateScenes, ZeroAreaTrianglesAreSkippedAndTheRestRenders) {
    scene::Mesh m;
    m.name = "/degenerate";
    m.subdivision.scheme = scene::SubdivisionScheme::None;
    // A point triangle, a collinear one, a repeated index, then one real triangle.
    m.points = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {-1, 0, 0}, {0, 0, 0}, {1, 0, 0}, {-1, -1, 0}, {1, -1, 0}, {0, 1, 0}};
    m.faceVertexCounts = {3, 3, 3, 3};
    m.faceVertexIndices = {0, 1, 2, 3, 4, 5, 6, 6, 7, 6, 7, 8};
    m.st.values.assign(m.points.size(), glm::vec2(0.5f));  // degenerate uvs too
    scene::Scene scene;
    scene.sourcePath = "degenerate.usda";
    addObject(scene, m, lambertWhite());
    RenderSettings s = smallSettings(32);
    s.keyLight = true;
    renderBothWays(scene, s, [&](const render::RenderedFrame& f, const char* pass) {
        EXPECT_NE(pixel(f, 16, 16), glm::vec4(s.backgroundColor, 1.0f)) << pass << ": the real triangle is missing";
    });
}

// NaN and infinite points are bad input (subdivision refuses them, naming the mesh and point);
// NaN authored normals shade as the default normal does.
TEST_F(DegenerateScenes, NonFinitePointsAreRefusedAndNonFiniteNormalsStillRender) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    for (float bad : {nan, inf}) {
        scene::Mesh m = planeMesh(1.0f);
        m.name = "/nonfinite";
        m.points[2].y = bad;
        scene::Scene scene;
        scene.sourcePath = "nonfinite.usda";
        addObject(scene, m, lambertWhite());
        render::TurntableRenderer r(device(), pool());
        try {
            r.setScene(scene, smallSettings(16));
            ADD_FAILURE() << "a non-finite point was accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("/nonfinite: point 2 is not finite"), std::string::npos) << e.what();
        }
    }
    {  // the same through a file: the error names the file, the mesh and the point
        const fs::path file = scratchDir() / "nan.usda";
        std::ofstream(file) << "#usda 1.0\ndef Mesh \"tri\"\n{\n    int[] faceVertexCounts = [3]\n"
                               "    int[] faceVertexIndices = [0, 1, 2]\n"
                               "    point3f[] points = [(0, 0, 0), (1, 0, 0), (0, nan, 0)]\n}\n";
        const scene::Scene scene = import::importScene(file);
        render::TurntableRenderer r(device(), pool());
        try {
            r.setScene(scene, smallSettings(16));
            ADD_FAILURE() << "a NaN point in a file was accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("nan.usda"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("mesh /tri: point 2 is not finite"), std::string::npos) << e.what();
        }
    }
    // Two quads side by side; the right one's authored normals are NaN.
    scene::Mesh m;
    m.name = "/nonfinite";
    m.subdivision.scheme = scene::SubdivisionScheme::None;
    m.points = {{-1, 0, 1}, {0, 0, 1}, {0, 0, -1}, {-1, 0, -1}, {1, 0, 1}, {1, 0, -1}};
    m.faceVertexCounts = {4, 4};
    m.faceVertexIndices = {0, 1, 2, 3, 1, 4, 5, 2};
    m.normals.values = {{0, 1, 0}, {0, 1, 0}, {0, 1, 0}, {0, 1, 0}, {nan, nan, nan}, {nan, nan, nan}};
    scene::Scene scene;
    scene.sourcePath = "nonfinite.usda";
    addObject(scene, m, lambertWhite());
    RenderSettings s = smallSettings(32);
    s.keyLight = true;
    renderBothWays(scene, s, [&](const render::RenderedFrame& f, const char* pass) {
        EXPECT_GT(drawnPixels(f, s), 64u) << pass << ": the quads are missing";
    });
}

TEST_F(DegenerateScenes, TenMillionTrianglesRender) {
    // A grid of 2237 x 2237 quads in the XY plane: 10,008,338 triangles.
    const int n = 2237;
    scene::Mesh m;
    m.name = "/grid";
    m.subdivision.scheme = scene::SubdivisionScheme::None;
    m.points.reserve(std::size_t(n + 1) * (n + 1));
    for (int y = 0; y <= n; ++y)
        for (int x = 0; x <= n; ++x) m.points.push_back({float(x) / n - 0.5f, float(y) / n - 0.5f, 0.0f});
    m.faceVertexCounts.assign(std::size_t(n) * n, 4);
    m.faceVertexIndices.reserve(std::size_t(n) * n * 4);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const int i = y * (n + 1) + x;
            for (int k : {i, i + 1, i + n + 2, i + n + 1}) m.faceVertexIndices.push_back(k);
        }
    scene::Scene scene;
    scene.sourcePath = "grid.usda";
    addObject(scene, std::move(m), lambertWhite());
    RenderSettings s = smallSettings(32);
    s.visibilityBuffer = true;
    render::TurntableRenderer r(device(), pool());
    r.setScene(scene, s);
    EXPECT_EQ(r.mainPass(s).pass, render::MainPass::Visibility);
    const render::RenderedFrame f = r.renderFrame(0, s, nullptr);
    EXPECT_TRUE(allFinite(f));
    EXPECT_NE(pixel(f, 16, 16), glm::vec4(s.backgroundColor, 1.0f));
}

class TextureSizes : public DegenerateScenes {
protected:
    // A w x h grey PNG, kept between runs (a 16k PNG takes seconds to write).
    static fs::path greyPng(std::uint32_t w, std::uint32_t h, std::uint8_t grey) {
        const fs::path dir = fs::temp_directory_path() / "heliograph-texture-sizes";
        fs::create_directories(dir);
        const fs::path file =
            dir / ("grey_" + std::to_string(w) + "x" + std::to_string(h) + "_" + std::to_string(grey) + ".png");
        if (!fs::exists(file)) {
            std::vector<std::uint8_t> bytes(std::size_t(w) * h, grey);
            const fs::path partial = file.string() + ".partial";
            image::writePng(partial, bytes, int(w), int(h), 1);
            fs::rename(partial, file);
        }
        return file;
    }
    // The centre pixel of a key-lit square of material m.
    glm::vec4 litSquare(const scene::Material& m, std::vector<std::string>& warnings) {
        scene::Scene scene;
        scene.sourcePath = "textured.usda";
        addObject(scene, planeMesh(1.0f), m);
        RenderSettings s = smallSettings(16);
        s.keyLight = true;
        render::TurntableRenderer r(device(), pool());
        r.setScene(scene, s);
        const render::RenderedFrame f = r.renderFrame(0, s, nullptr);
        EXPECT_TRUE(allFinite(f));
        warnings = r.warnings();
        return pixel(f, 8, 8);
    }
    // A grey texture of w x h shades as its colour given as the base colour factor does (the
    // sRGB texel decoded by the sampler, the factor by the sRGB curve here), within 0.5 %: a
    // third of one 8-bit step at 128 (1.7 %); on lavapipe the texel reads 0.36 % brighter.
    std::vector<std::string> expectShadesLikeItsColour(std::uint32_t w, std::uint32_t h) {
        const std::uint8_t grey = 128;
        scene::Material textured = lambertWhite();
        textured.baseColorTexture.path = greyPng(w, h, grey).string();
        textured.baseColorTexture.srgb = true;
        scene::Material flat = lambertWhite();
        const float v = grey / 255.0f;
        flat.baseColorFactor = glm::vec4(glm::vec3(std::pow((v + 0.055f) / 1.055f, 2.4f)), 1.0f);
        std::vector<std::string> warnings, none;
        const glm::vec4 a = litSquare(textured, warnings), b = litSquare(flat, none);
        EXPECT_GT(b.r, 0.05f) << "the square is not lit";
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], 5e-3 * b[c]) << w << "x" << h << " channel " << c;
        return warnings;
    }
};

TEST_F(TextureSizes, AOneTexelTextureShadesLikeItsColour) {
    const std::vector<std::string> warnings = expectShadesLikeItsColour(1, 1);
    EXPECT_TRUE(warnings.empty()) << ::testing::PrintToString(warnings);
}

TEST_F(TextureSizes, ASixteenKTextureIsReducedAndShadesLikeItsColour) {
    const std::vector<std::string> warnings = expectShadesLikeItsColour(16384, 16384);
    EXPECT_TRUE(anyWarningContains(warnings, "16384x16384")) << ::testing::PrintToString(warnings);
}

}  // namespace
}  // namespace heliograph::test
