// The MaterialX document as a USD layer: the prims and properties OpenUSD's usdMtlx presents
// (checked against the structure of its testUsdMtlxFileFormat baselines), composition through
// references and variants from a usda layer, and bad documents.
#include <gtest/gtest.h>

#include <fstream>

#include "formats/usd/import.h"
#include "formats/usd/mtlx_layer.h"
#include "formats/usd/stage.h"
#include "pipeline/core/error.h"
#include "tests/support/test_paths.h"

using namespace heliograph;
using namespace heliograph::usd;

namespace {
std::filesystem::path write(const std::filesystem::path& dir, const std::string& name, const std::string& text) {
    std::filesystem::create_directories((dir / name).parent_path());
    std::ofstream(dir / name) << text;
    return dir / name;
}

const char* kGold = R"(<?xml version="1.0"?>
<materialx version="1.38" colorspace="lin_rec709">
  <UsdPreviewSurface name="SR_gold" type="surfaceshader">
    <input name="diffuseColor" type="color3" value="0.944, 0.776, 0.373" />
    <input name="metallic" type="float" value="1" />
    <input name="roughness" type="float" value="0.02" />
  </UsdPreviewSurface>
  <surfacematerial name="USD_Gold" type="material">
    <input name="surfaceshader" type="surfaceshader" nodename="SR_gold" />
  </surfacematerial>
  <UsdPreviewSurface name="SR_red" type="surfaceshader">
    <input name="diffuseColor" type="color3" value="1 0 0" />
  </UsdPreviewSurface>
  <surfacematerial name="USD_Red" type="material">
    <input name="surfaceshader" type="surfaceshader" nodename="SR_red" />
  </surfacematerial>
</materialx>
)";

double number(const Value* v, int i = 0) {
    if (!v) return -1;
    if (const NumArray* a = v->numbers()) return a->data.at(std::size_t(i));
    double d = -1;
    v->asDouble(d);
    return d;
}
}  // namespace

TEST(usdMtlxLayer, PresentsMaterialsShadersAndConnectionsAsUsdMtlxDoes) {
    auto layer = readMtlxLayer(kGold, "gold.mtlx");
    const Spec* material = layer->spec(SdfPath("/MaterialX/Materials/USD_Gold"));
    ASSERT_TRUE(material);
    EXPECT_EQ(material->typeName, "Material");
    EXPECT_EQ(material->specifier, Specifier::Def);
    // The shader's authored values are on the material's interface.
    const Spec* diffuse = layer->spec(SdfPath("/MaterialX/Materials/USD_Gold.inputs:diffuseColor"));
    ASSERT_TRUE(diffuse);
    EXPECT_EQ(diffuse->typeName, "color3f");
    EXPECT_NEAR(number(diffuse->field("default"), 1), 0.776, 1e-9);
    const Spec* metallic = layer->spec(SdfPath("/MaterialX/Materials/USD_Gold.inputs:metallic"));
    ASSERT_TRUE(metallic);
    EXPECT_EQ(metallic->typeName, "float");
    // outputs:mtlx:surface -> the shader child, which references the shared shader definition.
    const Spec* out = layer->spec(SdfPath("/MaterialX/Materials/USD_Gold.outputs:mtlx:surface"));
    ASSERT_TRUE(out && out->field("connectionPaths"));
    EXPECT_EQ(out->field("connectionPaths")->listOp()->explicitItems.at(0).get<SdfPath>()->str(),
              "/MaterialX/Materials/USD_Gold/SR_gold.outputs:surface");
    const Spec* shader = layer->spec(SdfPath("/MaterialX/Materials/USD_Gold/SR_gold"));
    ASSERT_TRUE(shader && shader->field("references"));
    EXPECT_EQ(shader->field("references")->listOp()->prepended.at(0).get<Reference>()->primPath.str(),
              "/MaterialX/Shaders/SR_gold");
    const Spec* link = layer->spec(SdfPath("/MaterialX/Materials/USD_Gold/SR_gold.inputs:roughness"));
    ASSERT_TRUE(link && link->field("connectionPaths"));
    EXPECT_EQ(link->field("connectionPaths")->listOp()->explicitItems.at(0).get<SdfPath>()->str(),
              "/MaterialX/Materials/USD_Gold.inputs:roughness");
    const Spec* id = layer->spec(SdfPath("/MaterialX/Shaders/SR_gold.info:id"));
    ASSERT_TRUE(id);
    EXPECT_EQ(id->field("default")->get<Token>()->str, "ND_UsdPreviewSurface_surfaceshader");
    // The document's colour space is the layer's, as OpenUSD writes it.
    const Value* cld = layer->meta("customLayerData");
    ASSERT_TRUE(cld && cld->dictionary());
    std::string cs;
    cld->dictionary()->find("colorSpace")->asString(cs);
    EXPECT_EQ(cs, "lin_rec709");
    // "1 0 0": MaterialX separates values by commas or spaces.
    EXPECT_EQ(number(layer->spec(SdfPath("/MaterialX/Materials/USD_Red.inputs:diffuseColor"))->field("default"), 0), 1);
}

TEST(usdMtlxLayer, NodeGraphsAndGraphlessNodesAreReferencedIntoTheMaterial) {
    auto layer = readMtlxLayer(R"(<materialx version="1.38">
  <nodegraph name="NG">
    <image name="Image" type="vector3"><input name="file" type="filename" value="n.png" colorspace="raw"/></image>
    <normalmap name="nm" type="vector3"><input name="in" type="vector3" nodename="Image"/></normalmap>
    <output name="out_normal" type="vector3" nodename="nm"/>
  </nodegraph>
  <constant name="red" type="color3"><input name="value" type="color3" value="1,0,0"/></constant>
  <multiply name="half" type="color3"><input name="in1" type="color3" nodename="red"/>
    <input name="in2" type="float" value="0.5"/></multiply>
  <UsdPreviewSurface name="S" type="surfaceshader">
    <input name="normal" type="vector3" nodegraph="NG" output="out_normal"/>
    <input name="diffuseColor" type="color3" nodename="half"/>
  </UsdPreviewSurface>
  <surfacematerial name="M" type="material"><input name="surfaceshader" type="surfaceshader" nodename="S"/></surfacematerial>
</materialx>)",
                               "g.mtlx");
    auto target = [&](const std::string& p) {
        const Spec* s = layer->spec(SdfPath(p));
        return s && s->field("connectionPaths")
                   ? s->field("connectionPaths")->listOp()->explicitItems.at(0).get<SdfPath>()->str()
                   : std::string("(none)");
    };
    EXPECT_EQ(target("/MaterialX/Materials/M/S.inputs:normal"), "/MaterialX/Materials/M/NG.outputs:out_normal");
    EXPECT_EQ(target("/MaterialX/Materials/M/S.inputs:diffuseColor"),
              "/MaterialX/Materials/M/NodeGraphs/half.outputs:out");
    EXPECT_EQ(target("/MaterialX/NodeGraphs/NG.outputs:out_normal"), "/MaterialX/NodeGraphs/NG/nm.outputs:out");
    EXPECT_EQ(target("/MaterialX/NodeGraphs/NG/nm.inputs:in"), "/MaterialX/NodeGraphs/NG/Image.outputs:out");
    EXPECT_EQ(layer->spec(SdfPath("/MaterialX/Materials/M/NG"))->typeName, "NodeGraph");
    EXPECT_EQ(layer->spec(SdfPath("/MaterialX/NodeGraphs/half.info:id"))->field("default")->get<Token>()->str,
              "ND_multiply_color3FA");
    EXPECT_EQ(layer->spec(SdfPath("/MaterialX/NodeGraphs/NG/Image.info:id"))->field("default")->get<Token>()->str,
              "ND_image_vector3");
    const Spec* file = layer->spec(SdfPath("/MaterialX/NodeGraphs/NG/Image.inputs:file"));
    ASSERT_TRUE(file);
    EXPECT_EQ(file->typeName, "asset");
    EXPECT_EQ(file->field("default")->get<AssetPath>()->authored, "n.png");
    EXPECT_EQ(file->field("colorSpace")->get<Token>()->str, "raw");
    EXPECT_TRUE(layer->warnings.empty());
}

TEST(usdMtlxLayer, ComposesThroughReferencesAndVariantsOfAUsdaLayer) {
    auto dir = test::scratchDir();
    write(dir, "mtl/gold.mtlx", kGold);
    auto root = write(dir, "shot.usda", R"(#usda 1.0
def Scope "Looks" (
    references = @./mtl/gold.mtlx@</MaterialX/Materials>
) {
    over "USD_Gold" { float inputs:roughness = 0.5 }
}
def Sphere "Ball" (
    prepend apiSchemas = ["MaterialBindingAPI"]
    variants = { string look = "red" }
    prepend variantSets = "look"
) {
    variantSet "look" = {
        "gold" { rel material:binding = </Looks/USD_Gold> }
        "red" { rel material:binding = </Looks/USD_Red> }
    }
}
)");
    scene::Scene s = importUsd(root);
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].name, "/Looks/USD_Red");
    EXPECT_NEAR(s.materials[0].baseColorFactor.r, 1.0f, 1e-6);
    EXPECT_NEAR(s.materials[0].baseColorFactor.g, 0.0f, 1e-6);

    StageOptions gold;
    gold.variantSelections["look"] = "gold";
    s = importUsd(root, gold);
    ASSERT_EQ(s.materials.size(), 1u);
    const scene::Material& m = s.materials[0];
    EXPECT_EQ(m.name, "/Looks/USD_Gold");
    EXPECT_NEAR(m.baseColorFactor.g, 0.776f, 1e-6);
    EXPECT_EQ(m.metallicFactor, 1.0f);
    // The stronger usda layer's opinion on the promoted interface input wins.
    EXPECT_NEAR(m.roughnessFactor, 0.5f, 1e-6);
}

TEST(usdMtlxLayer, LeftOutElementsAreWarningsNotFailures) {
    auto layer = readMtlxLayer(R"(<materialx version="1.38">
  <look name="lookA"><materialassign name="ma" material="M" geom="/a"/></look>
  <variantset name="vs"/>
  <material name="Old"><shaderref name="sr" node="standard_surface"/></material>
  <standard_surface name="S" type="surfaceshader"/>
  <surfacematerial name="M" type="material"><input name="surfaceshader" type="surfaceshader" nodename="S"/></surfacematerial>
</materialx>)",
                               "w.mtlx");
    ASSERT_EQ(layer->warnings.size(), 3u);
    EXPECT_NE(layer->warnings[0].find("w.mtlx:2:"), std::string::npos) << layer->warnings[0];
    EXPECT_NE(layer->warnings[0].find("<look> 'lookA'"), std::string::npos) << layer->warnings[0];
    EXPECT_NE(layer->warnings[2].find("shaderref"), std::string::npos) << layer->warnings[2];
    EXPECT_TRUE(layer->spec(SdfPath("/MaterialX/Materials/M")));
}

TEST(usdMtlxLayer, BadDocumentsAreInputErrorsAtTheirLine) {
    auto expectError = [](const std::string& xml, int line, const std::string& needle) {
        try {
            readMtlxLayer(xml, "bad.mtlx");
            ADD_FAILURE() << "no error for " << xml;
        } catch (const InputError& e) {
            EXPECT_EQ(e.where().file, "bad.mtlx");
            EXPECT_EQ(e.where().line, line) << e.what();
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    expectError("<materialx>\n  <nodegraph name=\"a\">\n</materialx>\n", 3, "not a MaterialX document");
    expectError("<?xml version=\"1.0\"?>\n<usd/>\n", 2, "root element is <usd>");
    expectError("", 1, "not a MaterialX document");
    expectError(
        "<materialx>\n <constant name=\"a\" type=\"float\"/>\n <constant name=\"a\" type=\"float\"/>\n"
        "</materialx>",
        3, "duplicate MaterialX element name 'a'");
}

TEST(usdMtlxLayer, FilePrefixAndChannelsArePresented) {
    auto layer = readMtlxLayer(R"(<materialx version="1.38" fileprefix="tex/">
  <image name="img" type="color3"><input name="file" type="filename" value="a.png"/></image>
  <image name="abs" type="color3" fileprefix="other/"><input name="file" type="filename" value="/abs/b.png"/></image>
  <standard_surface name="S" type="surfaceshader">
    <input name="metalness" type="float" nodename="img" channels="g"/>
  </standard_surface>
  <surfacematerial name="M" type="material"><input name="surfaceshader" type="surfaceshader" nodename="S"/></surfacematerial>
</materialx>)",
                               "p.mtlx");
    EXPECT_EQ(
        layer->spec(SdfPath("/MaterialX/NodeGraphs/img.inputs:file"))->field("default")->get<AssetPath>()->authored,
        "tex/a.png");
    EXPECT_EQ(
        layer->spec(SdfPath("/MaterialX/NodeGraphs/abs.inputs:file"))->field("default")->get<AssetPath>()->authored,
        "/abs/b.png");
    // channels="g" becomes a swizzle node between the image and the input.
    const Spec* metal = layer->spec(SdfPath("/MaterialX/Materials/M/S.inputs:metalness"));
    ASSERT_TRUE(metal && metal->field("connectionPaths"));
    const std::string via = metal->field("connectionPaths")->listOp()->explicitItems.at(0).get<SdfPath>()->str();
    EXPECT_EQ(via, "/MaterialX/Materials/M/S_metalness_channels.outputs:out");
    EXPECT_EQ(layer->spec(SdfPath("/MaterialX/Materials/M/S_metalness_channels.info:id"))
                  ->field("default")
                  ->get<Token>()
                  ->str,
              "ND_swizzle_color3_float");
}
