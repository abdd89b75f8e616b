// Textures through colour management to the rendered pixel. Lit by a constant ambient of 1 and
// nothing else, the renderer's linear target holds ambient x albedo = the texel in the rendering
// space (linear Rec.709), so each render is checked against the fp64 conversion of the texel
// (colour_reference.h), not against another render of the same code:
//  - an ACEScg texture renders like its Rec.709 conversion (and unlike its values read as
//    Rec.709), whether declared by inputs:sourceColorSpace or by the colorSpace metadata;
//  - an sRGB-encoded 8-bit texture declared raw renders its codes / 255 (brighter in the mid
//    tones), declared sRGB (or auto) the decoded values.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <fstream>

#include "formats/colour/texture_spaces.h"
#include "formats/image/image_writers.h"
#include "stages/import/import_scene.h"
#include "stages/render/turntable.h"
#include "tests/formats/colour/colour_reference.h"
#include "tests/support/gpu_fixture.h"
#include "tests/support/test_paths.h"

namespace heliograph::test {
namespace {
namespace fs = std::filesystem;

// A quad facing the framing camera, its diffuse colour from one texture; `textureDecl` is the
// UsdUVTexture's colour-space opinion(s), `fileMeta` the inputs:file metadata block.
fs::path writeScene(const fs::path& dir, const std::string& texture, const std::string& textureDecl,
                    const std::string& fileMeta = "") {
    const fs::path p = dir / "quad.usda";
    std::ofstream(p) << fmt::format(R"(#usda 1.0
(
    defaultPrim = "World"
    upAxis = "Y"
)
def Xform "World"
{{
    def Mesh "Quad" (prepend apiSchemas = ["MaterialBindingAPI"])
    {{
        int[] faceVertexCounts = [4]
        int[] faceVertexIndices = [0, 1, 2, 3]
        point3f[] points = [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)]
        texCoord2f[] primvars:st = [(0, 0), (1, 0), (1, 1), (0, 1)] (interpolation = "vertex")
        uniform token subdivisionScheme = "none"
        rel material:binding = </World/Mat>
    }}
    def Material "Mat"
    {{
        token outputs:surface.connect = </World/Mat/Surface.outputs:surface>
        def Shader "Surface"
        {{
            uniform token info:id = "UsdPreviewSurface"
            color3f inputs:diffuseColor.connect = </World/Mat/Tex.outputs:rgb>
            float inputs:roughness = 1
            token outputs:surface
        }}
        def Shader "Tex"
        {{
            uniform token info:id = "UsdUVTexture"
            asset inputs:file = @{}@ {}
            {}
            float3 outputs:rgb
        }}
    }}
}}
)",
                                    texture, fileMeta, textureDecl);
    return p;
}

void writeUniformExr(const fs::path& p, glm::dvec3 c) {
    image::FloatImage img{8, 8, 3, {}};
    for (int i = 0; i < 64; ++i) img.pixels.insert(img.pixels.end(), {float(c.r), float(c.g), float(c.b)});
    image::writeExr(p, img);
}

void writeUniformPng(const fs::path& p, int code) {
    image::writePng(p, std::vector<std::uint8_t>(8 * 8 * 3, std::uint8_t(code)), 8, 8, 3);
}

class ColourRender : public GpuTest {
protected:
    // The centre pixel of the linear target (the quad covers it).
    glm::dvec3 render(const fs::path& scenePath, std::vector<std::string>* warnings = nullptr) {
        scene::Scene s = import::importScene(scenePath);
        auto report = colour::resolveTextureSpaces(s, {});
        if (warnings) *warnings = report.warnings;
        render::RenderSettings rs;
        rs.width = rs.height = 32;
        rs.frames = 1;
        rs.keyLight = false;
        rs.shadows = false;
        rs.ambient = glm::vec3(1.0f);
        rs.background = render::RenderSettings::Background::Color;
        render::TurntableRenderer r(device(), pool());
        r.setScene(s, rs);
        EXPECT_TRUE(r.warnings().empty()) << r.warnings().front();
        auto f = r.renderFrame(0, rs, nullptr, /*keepLinear=*/true);
        const float* p = &f.linearRgba[(std::size_t(16) * f.width + 16) * 4];
        EXPECT_NEAR(p[3], 1.0f, 1e-6f) << "the quad covers the centre";
        return {p[0], p[1], p[2]};
    }
};

void expectNear(glm::dvec3 got, glm::dvec3 want, double rel, const std::string& what) {
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(got[k], want[k], rel * std::max(0.05, want[k])) << what << " channel " << k;
}

TEST_F(ColourRender, AnAcesCgTextureRendersLikeItsRec709Conversion) {
    const fs::path dir = scratchDir();
    for (glm::dvec3 ap1 : {glm::dvec3(0.6, 0.3, 0.1), glm::dvec3(0.3, 0.45, 0.6), glm::dvec3(0.18)}) {
        const glm::dvec3 rec709 = ap1ToRec709() * ap1;
        ASSERT_GT(std::min({rec709.r, rec709.g, rec709.b}), 0.0)
            << "keep the test colours inside Rec.709: " << rec709.r << " " << rec709.g << " " << rec709.b;
        writeUniformExr(dir / "acescg.exr", ap1);
        writeUniformExr(dir / "rec709.exr", rec709);
        const glm::dvec3 a = render(writeScene(dir, "./acescg.exr", "token inputs:sourceColorSpace = \"acescg\""));
        const glm::dvec3 b = render(writeScene(dir, "./rec709.exr", "token inputs:sourceColorSpace = \"lin_rec709\""));
        const glm::dvec3 c = render(writeScene(dir, "./acescg.exr", "", "(colorSpace = \"ACEScg\")"));
        const glm::dvec3 raw = render(writeScene(dir, "./acescg.exr", "token inputs:sourceColorSpace = \"raw\""));
        // Half-float texels (11-bit mantissa) and texture filtering: 0.2 % of the value.
        expectNear(a, rec709, 2e-3, "ACEScg texture");
        expectNear(b, rec709, 2e-3, "its Rec.709 conversion");
        expectNear(c, rec709, 2e-3, "ACEScg by colorSpace metadata");
        expectNear(raw, ap1, 2e-3, "the same texels declared raw");
        if (ap1 != glm::dvec3(0.18)) EXPECT_GT(glm::length(a - raw), 0.02) << "the conversion must matter";
    }
}

TEST_F(ColourRender, AnSrgbEncodedTextureDeclaredRawReadsItsCodes) {
    const fs::path dir = scratchDir();
    for (int code : {64, 128, 200}) {
        writeUniformPng(dir / "srgb.png", code);
        const glm::dvec3 raw = render(writeScene(dir, "./srgb.png", "token inputs:sourceColorSpace = \"raw\""));
        const glm::dvec3 srgb = render(writeScene(dir, "./srgb.png", "token inputs:sourceColorSpace = \"sRGB\""));
        const glm::dvec3 autoCs = render(writeScene(dir, "./srgb.png", ""));
        // 8-bit texels are exact as raw; decoded as sRGB by the GPU's _SRGB format, lavapipe is
        // within 0.5 % of the IEC curve (0.45 % at code 64, 0.36 % at 128).
        expectNear(raw, glm::dvec3(code / 255.0), 1e-3, fmt::format("code {} declared raw", code));
        expectNear(srgb, glm::dvec3(srgbDecode(code / 255.0)), 5e-3, fmt::format("code {} declared sRGB", code));
        expectNear(autoCs, srgb, 1e-6, "auto is sRGB for an 8-bit colour texture");
        EXPECT_GT(raw.g, srgb.g + 0.15) << "read raw, sRGB codes are much brighter than decoded";
    }
}

TEST_F(ColourRender, AFloatTextureIsLinearUnlessDeclaredOtherwise) {
    // USD's auto rule: .exr is linear, even for a colour input (sRGB-decoding it would darken it).
    const fs::path dir = scratchDir();
    writeUniformExr(dir / "linear.exr", glm::dvec3(0.5, 0.25, 0.125));
    expectNear(render(writeScene(dir, "./linear.exr", "")), glm::dvec3(0.5, 0.25, 0.125), 2e-3, "auto .exr");
}

TEST_F(ColourRender, AnUnknownColourSpaceWarnsAndReadsTheTexelsAsStored) {
    const fs::path dir = scratchDir();
    writeUniformExr(dir / "tex.exr", glm::dvec3(0.4));
    std::vector<std::string> warnings;
    const glm::dvec3 v = render(writeScene(dir, "./tex.exr", "token inputs:sourceColorSpace = \"no_such_space\""), &warnings);
    expectNear(v, glm::dvec3(0.4), 2e-3, "unknown colour space");
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("no_such_space"), std::string::npos) << warnings[0];
}

}  // namespace
}  // namespace heliograph::test
