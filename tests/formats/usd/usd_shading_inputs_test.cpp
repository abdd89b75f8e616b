// Inputs read as UsdPreviewSurface's spec (and Storm) reads them: a UsdPrimvarReader feeding
// diffuseColor gives the bound mesh that primvar as its vertex colour, or the reader's fallback
// where the mesh has none; a UsdUVTexture without a file gives its fallback. The MaterialX
// geompropvalue node takes the same path. And UsdLux's inputs:normalize is read.
#include <gtest/gtest.h>

#include <fstream>

#include "formats/usd/import.h"
#include "tests/support/test_paths.h"

using namespace heliograph;
using namespace heliograph::usd;

namespace {
const scene::Mesh* meshNamed(const scene::Scene& s, const std::string& name) {
    for (auto& m : s.meshes)
        if (m.name == name) return &m;
    return nullptr;
}

scene::Scene importText(const std::string& usda, const std::string& mtlx = "") {
    auto dir = test::scratchDir();
    std::ofstream(dir / "shot.usda") << usda;
    if (!mtlx.empty()) std::ofstream(dir / "m.mtlx") << mtlx;
    return importUsd(dir / "shot.usda");
}

const char* kReaderScene = R"(#usda 1.0
def Material "M" {
    string inputs:name = "tint"
    token outputs:surface.connect = </M/S.outputs:surface>
    def Shader "S" {
        uniform token info:id = "UsdPreviewSurface"
        color3f inputs:diffuseColor = (1, 0, 0)
        color3f inputs:diffuseColor.connect = </M/R.outputs:result>
        token outputs:surface
    }
    def Shader "R" {
        uniform token info:id = "UsdPrimvarReader_float3"
        string inputs:varname.connect = </M.inputs:name>
        float3 inputs:fallback = (0, 0, 1)
        float3 outputs:result
    }
}
def Sphere "WithIt" ( prepend apiSchemas = ["MaterialBindingAPI"] ) {
    rel material:binding = </M>
    color3f[] primvars:tint = [(0, 1, 0)]
    color3f[] primvars:displayColor = [(1, 1, 1)]
}
def Sphere "WithoutIt" ( prepend apiSchemas = ["MaterialBindingAPI"] ) {
    rel material:binding = </M>
    color3f[] primvars:displayColor = [(1, 1, 1)]
}
)";
}  // namespace

TEST(usdShadingInputs, PrimvarReaderFeedsTheVertexColourOrItsFallback) {
    scene::Scene s = importText(kReaderScene);
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_TRUE(s.materials[0].vertexColor);
    EXPECT_EQ(glm::vec3(s.materials[0].baseColorFactor), glm::vec3(1.0f));
    const scene::Mesh* with = meshNamed(s, "/WithIt");
    const scene::Mesh* without = meshNamed(s, "/WithoutIt");
    ASSERT_TRUE(with && without);
    ASSERT_EQ(with->displayColor.values.size(), 1u);
    EXPECT_EQ(with->displayColor.values[0], glm::vec3(0, 1, 0));  // primvars:tint, through the interface
    ASSERT_EQ(without->displayColor.values.size(), 1u);
    EXPECT_EQ(without->displayColor.values[0], glm::vec3(0, 0, 1));  // the reader's fallback
}

TEST(usdShadingInputs, TextureWithoutAFileGivesItsFallback) {
    scene::Scene s = importText(R"(#usda 1.0
def Material "M" {
    token outputs:surface.connect = </M/S.outputs:surface>
    def Shader "S" {
        uniform token info:id = "UsdPreviewSurface"
        color3f inputs:diffuseColor = (1, 0, 0)
        color3f inputs:diffuseColor.connect = </M/T.outputs:rgb>
        float inputs:roughness.connect = </M/T.outputs:g>
        token outputs:surface
    }
    def Shader "T" {
        uniform token info:id = "UsdUVTexture"
        asset inputs:file = @missing.png@
        float4 inputs:fallback = (0, 0.25, 1, 1)
        float3 outputs:rgb
        float outputs:g
    }
}
def Sphere "Ball" ( prepend apiSchemas = ["MaterialBindingAPI"] ) { rel material:binding = </M> }
)");
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(glm::vec3(s.materials[0].baseColorFactor), glm::vec3(0, 0.25f, 1));
    EXPECT_FALSE(s.materials[0].baseColorTexture.valid());
    EXPECT_NEAR(s.materials[0].roughnessFactor, 0.25f, 1e-6);
    bool warned = false;
    for (auto& w : s.warnings)
        warned = warned || w.find("missing.png not found; using the fallback") != std::string::npos;
    EXPECT_TRUE(warned);
}

TEST(usdShadingInputs, GeompropvalueIsAPrimvarOfTheMesh) {
    scene::Scene s = importText(R"(#usda 1.0
def Scope "Looks" ( references = @./m.mtlx@</MaterialX/Materials> ) {}
def Sphere "Ball" ( prepend apiSchemas = ["MaterialBindingAPI"] ) {
    rel material:binding = </Looks/M>
    color3f[] primvars:paint = [(0.5, 0.25, 1)]
}
def Sphere "Bare" ( prepend apiSchemas = ["MaterialBindingAPI"] ) { rel material:binding = </Looks/M> }
)",
                                R"(<materialx version="1.39">
  <geompropvalue name="paint" type="color3"><input name="geomprop" type="string" value="paint"/>
    <input name="default" type="color3" value="0.1, 0.2, 0.3"/></geompropvalue>
  <standard_surface name="S" type="surfaceshader"><input name="base" type="float" value="1"/>
    <input name="base_color" type="color3" nodename="paint"/></standard_surface>
  <surfacematerial name="M" type="material"><input name="surfaceshader" type="surfaceshader" nodename="S"/>
  </surfacematerial>
</materialx>)");
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_TRUE(s.materials[0].vertexColor);
    const scene::Mesh* ball = meshNamed(s, "/Ball");
    const scene::Mesh* bare = meshNamed(s, "/Bare");
    ASSERT_TRUE(ball && bare);
    EXPECT_EQ(ball->displayColor.values.at(0), glm::vec3(0.5f, 0.25f, 1.0f));
    EXPECT_NEAR(bare->displayColor.values.at(0).g, 0.2f, 1e-6);
}

// UsdPreviewSurface's opacity scales the diffuse only ("even a fully transparent object still
// receives lighting", its spec; Storm): opacity 0 is still a blended, specular surface.
TEST(usdShadingInputs, PreviewSurfaceOpacityKeepsTheSpecular) {
    scene::Scene s = importText(R"(#usda 1.0
def Material "Glass" {
    token outputs:surface.connect = </Glass/S.outputs:surface>
    def Shader "S" {
        uniform token info:id = "UsdPreviewSurface"
        float inputs:opacity = 0
        token outputs:surface
    }
}
def Material "Solid" {
    token outputs:surface.connect = </Solid/S.outputs:surface>
    def Shader "S" {
        uniform token info:id = "UsdPreviewSurface"
        token outputs:surface
    }
}
def Sphere "A" ( prepend apiSchemas = ["MaterialBindingAPI"] ) { rel material:binding = </Glass> }
def Sphere "B" ( prepend apiSchemas = ["MaterialBindingAPI"] ) { rel material:binding = </Solid> }
)");
    ASSERT_EQ(s.materials.size(), 2u);
    for (const scene::Material& m : s.materials) {
        const bool glass = m.name == "/Glass";
        EXPECT_EQ(m.alphaMode, glass ? scene::AlphaMode::Blend : scene::AlphaMode::Opaque) << m.name;
        EXPECT_EQ(m.specularThroughOpacity, glass) << m.name;
        EXPECT_EQ(m.baseColorFactor.a, glass ? 0.0f : 1.0f) << m.name;
    }
}

TEST(usdShadingInputs, UsdLuxNormalizeIsRead) {
    scene::Scene s = importText(R"(#usda 1.0
def SphereLight "A" { bool inputs:normalize = 1
    float inputs:radius = 2 }
def SphereLight "B" { float inputs:radius = 2 }
)");
    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_TRUE(s.lights[0].normalize);
    EXPECT_FALSE(s.lights[1].normalize);
}
