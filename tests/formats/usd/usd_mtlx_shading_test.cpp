// MaterialX shading models and node graphs into the metallic-roughness material: each mapping
// against the model's own definition (its documented defaults and the closed-form folding of
// affine node chains), colour spaces, and what does not fold (a warning naming the node).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "formats/usd/import.h"
#include "formats/usd/shading_mtlx_surfaces.h"
#include "tests/support/test_paths.h"

using namespace heliograph;
using namespace heliograph::usd;

namespace {
// Imports a sphere bound to material M of the document `body` (the inside of <materialx>).
scene::Scene importMaterial(const std::string& body, const std::string& attrs = "") {
    auto dir = test::scratchDir();
    std::ofstream(dir / "m.mtlx") << "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\"" << attrs << ">\n"
                                  << body << "\n</materialx>\n";
    std::ofstream(dir / "tex.png") << "not decoded by import";
    std::ofstream(dir / "shot.usda") << R"(#usda 1.0
def Scope "Looks" ( references = @./m.mtlx@</MaterialX/Materials> ) {}
def Sphere "Ball" ( prepend apiSchemas = ["MaterialBindingAPI"] ) { rel material:binding = </Looks/M> }
)";
    return importUsd(dir / "shot.usda");
}

std::string surface(const std::string& category, const std::string& inputs) {
    return "<" + category + " name=\"S\" type=\"surfaceshader\">" + inputs + "</" + category +
           ">\n<surfacematerial name=\"M\" type=\"material\"><input name=\"surfaceshader\" type=\"surfaceshader\" "
           "nodename=\"S\"/></surfacematerial>";
}

bool warned(const scene::Scene& s, const std::string& needle) {
    for (auto& w : s.warnings)
        if (w.find(needle) != std::string::npos) return true;
    return false;
}

std::string allWarnings(const scene::Scene& s) {
    std::string out;
    for (auto& w : s.warnings) out += w + "\n";
    return out;
}

float f0(float ior) { return std::pow((ior - 1) / (ior + 1), 2.0f); }
}  // namespace

TEST(usdMtlxShading, StandardSurfaceDefaultsAndInputs) {
    scene::Scene d = importMaterial(surface("standard_surface", ""));
    ASSERT_EQ(d.materials.size(), 1u);
    // Standard Surface's defaults: base 0.8 x base_color 1, metalness 0, specular_roughness 0.2,
    // specular_IOR 1.5.
    EXPECT_NEAR(d.materials[0].baseColorFactor.r, 0.8f, 1e-6);
    EXPECT_NEAR(d.materials[0].roughnessFactor, 0.2f, 1e-6);
    EXPECT_NEAR(d.materials[0].ior, 1.5f, 1e-4);
    EXPECT_EQ(d.materials[0].metallicFactor, 0.0f);

    scene::Scene s = importMaterial(surface("standard_surface", R"(
      <input name="base" type="float" value="0.5"/>
      <input name="base_color" type="color3" value="0.2, 0.4, 0.6"/>
      <input name="metalness" type="float" value="1"/>
      <input name="specular_roughness" type="float" value="0.35"/>
      <input name="emission" type="float" value="2"/>
      <input name="emission_color" type="color3" value="1, 0.5, 0"/>
      <input name="opacity" type="color3" value="0.5, 0.5, 0.5"/>
      <input name="transmission" type="float" value="0.3"/>)"));
    const scene::Material& m = s.materials[0];
    EXPECT_NEAR(m.baseColorFactor.g, 0.2f, 1e-6);
    EXPECT_NEAR(m.baseColorFactor.b, 0.3f, 1e-6);
    EXPECT_NEAR(m.baseColorFactor.a, 0.5f, 1e-6);
    EXPECT_EQ(m.alphaMode, scene::AlphaMode::Blend);
    EXPECT_FALSE(m.specularThroughOpacity);  // MaterialX opacity is coverage: it hides all
    EXPECT_EQ(m.metallicFactor, 1.0f);
    EXPECT_NEAR(m.roughnessFactor, 0.35f, 1e-6);
    EXPECT_NEAR(m.emissiveFactor.r, 2.0f, 1e-6);
    EXPECT_NEAR(m.emissiveFactor.g, 1.0f, 1e-6);
    EXPECT_TRUE(warned(s, "transmission is not supported")) << allWarnings(s);
}

TEST(usdMtlxShading, SpecularWeightColourAndIorBecomeTheDielectricsF0) {
    scene::Scene s = importMaterial(surface("standard_surface", R"(
      <input name="specular" type="float" value="0.5"/>
      <input name="specular_IOR" type="float" value="2.0"/>)"));
    const float ior = s.materials[0].ior;
    EXPECT_NEAR(f0(ior), 0.5f * f0(2.0f), 1e-5);
    EXPECT_NEAR(f0(effectiveIor(1.0f, glm::vec3(0.0f, 1.0f, 0.0f), 1.5f)), 0.7152f * 0.04f, 1e-5);
}

TEST(usdMtlxShading, OpenPbrSurface) {
    scene::Scene s = importMaterial(surface("open_pbr_surface", R"(
      <input name="base_weight" type="float" value="1"/>
      <input name="base_color" type="color3" value="0.9, 0.1, 0.1"/>
      <input name="base_metalness" type="float" value="0.25"/>
      <input name="specular_roughness" type="float" value="0.6"/>
      <input name="coat_weight" type="float" value="1"/>
      <input name="coat_roughness" type="float" value="0.1"/>
      <input name="coat_color" type="color3" value="1, 1, 0.5"/>
      <input name="emission_luminance" type="float" value="10"/>
      <input name="geometry_opacity" type="float" value="0.25"/>)"));
    const scene::Material& m = s.materials[0];
    EXPECT_NEAR(m.baseColorFactor.r, 0.9f, 1e-6);
    EXPECT_NEAR(m.baseColorFactor.b, 0.05f, 1e-6);  // seen through the yellow coat
    EXPECT_NEAR(m.metallicFactor, 0.25f, 1e-6);
    EXPECT_NEAR(m.roughnessFactor, 0.1f, 1e-6);  // the full-weight coat is the smoother lobe
    EXPECT_NEAR(m.emissiveFactor.g, 10.0f, 1e-5);
    EXPECT_NEAR(m.baseColorFactor.a, 0.25f, 1e-6);
    // Defaults: roughness 0.3, base colour 0.8.
    scene::Scene d = importMaterial(surface("open_pbr_surface", ""));
    EXPECT_NEAR(d.materials[0].roughnessFactor, 0.3f, 1e-6);
    EXPECT_NEAR(d.materials[0].baseColorFactor.g, 0.8f, 1e-6);
}

TEST(usdMtlxShading, GltfPbr) {
    scene::Scene s = importMaterial(surface("gltf_pbr", R"(
      <input name="base_color" type="color3" value="0.1, 0.2, 0.3"/>
      <input name="metallic" type="float" value="0"/>
      <input name="roughness" type="float" value="0.4"/>
      <input name="alpha" type="float" value="0.3"/>
      <input name="alpha_mode" type="integer" value="1"/>
      <input name="alpha_cutoff" type="float" value="0.2"/>
      <input name="emissive" type="color3" value="1, 1, 1"/>
      <input name="emissive_strength" type="float" value="3"/>)"));
    const scene::Material& m = s.materials[0];
    EXPECT_NEAR(m.baseColorFactor.b, 0.3f, 1e-6);
    EXPECT_EQ(m.metallicFactor, 0.0f);
    EXPECT_NEAR(m.roughnessFactor, 0.4f, 1e-6);
    EXPECT_EQ(m.alphaMode, scene::AlphaMode::Mask);
    EXPECT_NEAR(m.alphaCutoff, 0.2f, 1e-6);
    EXPECT_NEAR(m.baseColorFactor.a, 0.3f, 1e-6);
    EXPECT_NEAR(m.emissiveStrength, 3.0f, 1e-6);
    scene::Scene d = importMaterial(surface("gltf_pbr", ""));
    EXPECT_EQ(d.materials[0].metallicFactor, 1.0f);  // gltf_pbr's defaults: metallic 1, roughness 1
    EXPECT_EQ(d.materials[0].roughnessFactor, 1.0f);
}

TEST(usdMtlxShading, AffineNodeChainsFoldIntoTheTexturesScaleAndBias) {
    scene::Scene s = importMaterial(R"(
  <nodegraph name="NG">
    <texcoord name="uv" type="vector2"/>
    <tiledimage name="base" type="color3">
      <input name="file" type="filename" value="tex.png" colorspace="srgb_texture"/>
      <input name="texcoord" type="vector2" nodename="uv"/>
      <input name="uvtiling" type="vector2" value="2, 4"/>
      <input name="uvoffset" type="vector2" value="1, 2"/>
    </tiledimage>
    <multiply name="tint" type="color3"><input name="in1" type="color3" nodename="base"/>
      <input name="in2" type="color3" value="0.5, 0.25, 1"/></multiply>
    <mix name="m" type="color3"><input name="fg" type="color3" nodename="tint"/>
      <input name="bg" type="color3" value="1, 1, 1"/><input name="mix" type="float" value="0.75"/></mix>
    <image name="orm" type="color3"><input name="file" type="filename" value="tex.png"/></image>
    <extract name="rough" type="float"><input name="in" type="color3" nodename="orm"/>
      <input name="index" type="integer" value="1"/></extract>
    <output name="color" type="color3" nodename="m"/>
    <output name="roughness" type="float" nodename="rough"/>
  </nodegraph>)" + surface("standard_surface", R"(
      <input name="base" type="float" value="1"/>
      <input name="base_color" type="color3" nodegraph="NG" output="color"/>
      <input name="specular_roughness" type="float" nodegraph="NG" output="roughness"/>)"));
    ASSERT_EQ(s.materials.size(), 1u) << allWarnings(s);
    const scene::Material& m = s.materials[0];
    const scene::TextureRef& t = m.baseColorTexture;
    ASSERT_TRUE(t.valid()) << allWarnings(s);
    EXPECT_TRUE(t.srgb);
    EXPECT_EQ(t.colorSpace, "srgb_texture");
    // 0.75 * (texel * (0.5, 0.25, 1)) + 0.25 * 1.
    EXPECT_NEAR(t.scale.r, 0.375f, 1e-6);
    EXPECT_NEAR(t.scale.g, 0.1875f, 1e-6);
    EXPECT_NEAR(t.scale.b, 0.75f, 1e-6);
    EXPECT_NEAR(t.bias.r, 0.25f, 1e-6);
    EXPECT_EQ(glm::vec3(m.baseColorFactor), glm::vec3(1.0f));
    // NG_tiledimage: uv * uvtiling - uvoffset / uvtiling.
    EXPECT_NEAR(t.transform.scale.x, 2.0f, 1e-6);
    EXPECT_NEAR(t.transform.scale.y, 4.0f, 1e-6);
    EXPECT_NEAR(t.transform.offset.x, -0.5f, 1e-6);
    EXPECT_NEAR(t.transform.offset.y, -0.5f, 1e-6);
    // extract index 1: the green channel, linear (no colour space declared).
    EXPECT_EQ(m.roughnessTexture.channel, 1);
    EXPECT_FALSE(m.roughnessTexture.srgb);
    EXPECT_EQ(m.roughnessFactor, 1.0f);
    EXPECT_TRUE(s.warnings.empty()) << allWarnings(s);
}

TEST(usdMtlxShading, ColourSpacesOfValuesAreConvertedToLinearRec709) {
    scene::Scene s = importMaterial(surface("standard_surface", R"(
      <input name="base" type="float" value="1"/>
      <input name="base_color" type="color3" value="0.5, 0.5, 0.5" colorspace="srgb_texture"/>
      <input name="emission" type="float" value="1"/>
      <input name="emission_color" type="color3" value="1, 0, 0"/>)"),
                                    " colorspace=\"acescg\"");
    const scene::Material& m = s.materials[0];
    EXPECT_NEAR(m.baseColorFactor.r, 0.21404f, 1e-4);  // the sRGB decode of 0.5
    // The document's acescg applies to emission_color: AP1 red in Rec.709.
    EXPECT_NEAR(m.emissiveFactor.r, 1.70505f, 1e-4);
    EXPECT_NEAR(m.emissiveFactor.g, -0.13026f, 1e-4);
}

TEST(usdMtlxShading, WhatDoesNotFoldIsAWarningNamingTheNode) {
    scene::Scene s = importMaterial(R"(
  <image name="a" type="color3"><input name="file" type="filename" value="tex.png"/></image>
  <image name="b" type="color3"><input name="file" type="filename" value="tex.png"/></image>
  <multiply name="ab" type="color3"><input name="in1" type="color3" nodename="a"/>
    <input name="in2" type="color3" nodename="b"/></multiply>
  <noise2d name="n" type="float"/>)" +
                                    surface("standard_surface", R"(
      <input name="base_color" type="color3" nodename="ab"/>
      <input name="specular_roughness" type="float" nodename="n"/>)"));
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_TRUE(warned(s, "/Looks/M/NodeGraphs/ab>: multiply of two varying values")) << allWarnings(s);
    EXPECT_TRUE(warned(s, "/Looks/M/NodeGraphs/n>: MaterialX node ND_noise2d_float is not supported"))
        << allWarnings(s);
    // The fallbacks: in1 alone, and the input's default.
    EXPECT_TRUE(s.materials[0].baseColorTexture.valid());
    EXPECT_NEAR(s.materials[0].roughnessFactor, 0.2f, 1e-6);
}

TEST(usdMtlxShading, UsdPreviewSurfaceNormalMapGraph) {
    scene::Scene s = importMaterial(R"(
  <nodegraph name="NG_NormalMap">
    <image name="Image" type="vector3"><input name="file" type="filename" value="tex.png" colorspace="raw"/></image>
    <normalmap name="normalMap" type="vector3"><input name="in" type="vector3" nodename="Image"/>
      <input name="scale" type="float" value="0.5"/></normalmap>
    <output name="out_normal" type="vector3" nodename="normalMap"/>
  </nodegraph>)" + surface("UsdPreviewSurface", R"(
      <input name="diffuseColor" type="color3" value="1, 1, 1"/>
      <input name="roughness" type="float" value="0.2"/>
      <input name="normal" type="vector3" nodegraph="NG_NormalMap" output="out_normal"/>)"));
    const scene::Material& m = s.materials[0];
    ASSERT_TRUE(m.normalTexture.valid()) << allWarnings(s);
    EXPECT_EQ(m.normalTexture.scale, glm::vec4(2.0f));
    EXPECT_EQ(m.normalTexture.bias, glm::vec4(-1.0f));
    EXPECT_EQ(m.normalTexture.colorSpace, "raw");
    EXPECT_FALSE(m.normalTexture.srgb);
    EXPECT_NEAR(m.normalScale, 0.5f, 1e-6);
    EXPECT_NEAR(m.roughnessFactor, 0.2f, 1e-6);
    EXPECT_EQ(glm::vec3(m.baseColorFactor), glm::vec3(1.0f));
}
