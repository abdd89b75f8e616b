#include <gtest/gtest.h>

#include <fstream>

#include "formats/usd/gprims.h"
#include "formats/usd/import.h"
#include "formats/usd/shading.h"
#include "pipeline/core/error.h"
#include "tests/support/test_paths.h"

using namespace heliograph;
using namespace heliograph::usd;

namespace {
std::filesystem::path sceneFile() { return test::testData() / "usd" / "import" / "scene.usda"; }

const scene::Mesh* meshNamed(const scene::Scene& s, const std::string& name) {
    for (auto& m : s.meshes)
        if (m.name == name) return &m;
    return nullptr;
}
const scene::Instance* instanceOf(const scene::Scene& s, const std::string& path) {
    for (auto& i : s.instances)
        if (i.path == path) return &i;
    return nullptr;
}
int materialNamed(const scene::Scene& s, const std::string& name) {
    for (std::size_t i = 0; i < s.materials.size(); ++i)
        if (s.materials[i].name == name) return static_cast<int>(i);
    return -1;
}

std::filesystem::path writeLayer(const std::string& name, const std::string& text) {
    auto path = test::scratchDir() / name;
    std::ofstream(path) << text;
    return path;
}

std::string meshLayer(const std::string& counts, const std::string& indices) {
    return "#usda 1.0\ndef Mesh \"Bad\"\n{\n    point3f[] points = [(0,0,0), (1,0,0), (1,1,0), (0,1,0)]\n"
           "    int[] faceVertexCounts = " +
           counts + "\n    int[] faceVertexIndices = " + indices + "\n}\n";
}

void expectTopologyError(const std::string& counts, const std::string& indices, const std::string& needle) {
    auto path = writeLayer("bad.usda", meshLayer(counts, indices));
    try {
        importUsd(path);
        FAIL() << "no error for " << counts << " / " << indices;
    } catch (const InputError& e) {
        std::string what = e.what();
        EXPECT_NE(what.find("</Bad>"), std::string::npos) << what;
        EXPECT_NE(what.find(needle), std::string::npos) << what;
        EXPECT_EQ(e.where().file, path.string());
        EXPECT_GT(e.where().line, 0);
    }
}
}  // namespace

TEST(usdImport, StageMetadata) {
    auto s = importUsd(sceneFile());
    EXPECT_EQ(s.upAxis, scene::UpAxis::Z);
    EXPECT_EQ(s.metersPerUnit, 1.0);
    EXPECT_EQ(s.sourcePath, sceneFile().lexically_normal().string());
}

TEST(usdImport, MeshAttributesAndSubdivisionTags) {
    auto s = importUsd(sceneFile());
    const scene::Mesh* m = meshNamed(s, "/World/Quad");
    ASSERT_TRUE(m);
    EXPECT_EQ(m->points.size(), 6u);
    EXPECT_EQ(m->faceVertexCounts, (std::vector<int>{4, 4}));
    EXPECT_EQ(m->faceVertexIndices.size(), 8u);
    // primvars:normals wins over normals, with its indices and interpolation.
    EXPECT_EQ(m->normals.interpolation, scene::Interpolation::Uniform);
    EXPECT_EQ(m->normals.values.size(), 2u);
    EXPECT_EQ(m->normals.indices, (std::vector<int>{0, 0}));
    EXPECT_EQ(m->st.interpolation, scene::Interpolation::FaceVarying);
    EXPECT_EQ(m->st.indices.size(), 8u);
    EXPECT_EQ(m->displayColor.interpolation, scene::Interpolation::Constant);
    EXPECT_EQ(m->displayColor.values.at(0), glm::vec3(1, 0, 0));
    EXPECT_FLOAT_EQ(m->displayOpacity.values.at(0), 0.5f);
    EXPECT_TRUE(m->leftHanded);
    EXPECT_TRUE(m->doubleSided);
    const auto& t = m->subdivision;
    EXPECT_EQ(t.scheme, scene::SubdivisionScheme::Loop);
    EXPECT_EQ(t.interpolateBoundary, "edgeOnly");
    EXPECT_EQ(t.faceVaryingLinearInterpolation, "all");
    EXPECT_EQ(t.triangleSubdivisionRule, "smooth");
    EXPECT_EQ(t.cornerIndices, std::vector<int>{0});
    EXPECT_EQ(t.cornerSharpnesses, std::vector<float>{10});
    EXPECT_EQ(t.creaseIndices, (std::vector<int>{1, 2}));
    EXPECT_EQ(t.creaseLengths, std::vector<int>{2});
    EXPECT_EQ(t.creaseSharpnesses, std::vector<float>{3});
    EXPECT_EQ(t.holeIndices, std::vector<int>{1});
    ASSERT_EQ(m->subsets.size(), 1u);
    EXPECT_EQ(m->subsets[0].faceIndices, std::vector<int>{0});
    EXPECT_EQ(m->subsets[0].material, materialNamed(s, "/World/Looks/Textured"));
    const scene::Instance* inst = instanceOf(s, "/World/Quad");
    ASSERT_TRUE(inst);
    EXPECT_EQ(inst->worldTransform[3], glm::dvec4(10, 0, 0, 1));
}

TEST(usdImport, UnauthoredSchemeIsCatmullClark) {
    auto s = importUsd(sceneFile());
    const scene::Mesh* m = meshNamed(s, "/World/UvMapMesh");
    ASSERT_TRUE(m);
    EXPECT_EQ(m->subdivision.scheme, scene::SubdivisionScheme::CatmullClark);
    EXPECT_EQ(m->subdivision.interpolateBoundary, "edgeAndCorner");
}

TEST(usdImport, BindingsPreviewPurposeAndInheritance) {
    auto s = importUsd(sceneFile());
    const scene::Mesh* uv = meshNamed(s, "/World/UvMapMesh");
    ASSERT_TRUE(uv);
    EXPECT_EQ(uv->material, materialNamed(s, "/World/Looks/Textured"));  // :preview wins
    // The st set follows the material's primvar reader varname.
    ASSERT_EQ(uv->st.values.size(), 3u);
    EXPECT_EQ(uv->st.values[1], glm::vec2(1, 0));
    const scene::Mesh* quad = meshNamed(s, "/World/Quad");
    EXPECT_EQ(quad->material, -1);
    EXPECT_EQ(instanceOf(s, "/World/Quad")->materialOverride, materialNamed(s, "/World/Looks/Plastic"));
}

TEST(usdImport, VisibilityAndPurpose) {
    auto s = importUsd(sceneFile());
    EXPECT_FALSE(meshNamed(s, "/World/Hidden/NotDrawn"));
    EXPECT_FALSE(meshNamed(s, "/World/Proxy"));
    EXPECT_TRUE(meshNamed(s, "/World/RenderPurpose"));
}

TEST(usdImport, PreviewSurfaceAndTextures) {
    auto s = importUsd(sceneFile());
    int plastic = materialNamed(s, "/World/Looks/Plastic");
    ASSERT_GE(plastic, 0);
    const auto& p = s.materials[plastic];
    EXPECT_EQ(p.baseColorFactor, glm::vec4(0.8f, 0.1f, 0.1f, 1.0f));
    EXPECT_FLOAT_EQ(p.roughnessFactor, 0.25f);
    EXPECT_FLOAT_EQ(p.metallicFactor, 0.0f);
    EXPECT_FLOAT_EQ(p.ior, 1.5f);
    EXPECT_EQ(p.alphaMode, scene::AlphaMode::Opaque);

    const auto& t = s.materials.at(materialNamed(s, "/World/Looks/Textured"));
    auto dir = (test::testData() / "usd" / "import" / "textures").lexically_normal();
    EXPECT_EQ(t.baseColorTexture.path, (dir / "albedo.png").string());
    EXPECT_EQ(t.baseColorTexture.channel, -1);
    EXPECT_TRUE(t.baseColorTexture.srgb);
    EXPECT_EQ(t.baseColorTexture.wrapS, scene::Wrap::Clamp);
    EXPECT_EQ(t.baseColorTexture.wrapT, scene::Wrap::Mirror);
    EXPECT_EQ(t.baseColorTexture.scale, glm::vec4(2, 2, 2, 1));
    EXPECT_NEAR(t.baseColorTexture.transform.rotation, 1.5707963f, 1e-5f);
    EXPECT_EQ(t.baseColorTexture.transform.scale, glm::vec2(2, 3));
    EXPECT_EQ(t.baseColorTexture.transform.offset, glm::vec2(0.5f, 0.25f));
    EXPECT_EQ(t.baseColorTexture.mimeType, "image/png");
    EXPECT_EQ(t.roughnessTexture.channel, 1);
    EXPECT_EQ(t.metallicTexture.channel, 2);
    EXPECT_EQ(t.occlusionTexture.channel, 0);
    EXPECT_FALSE(t.roughnessTexture.srgb);
    EXPECT_EQ(t.alphaMode, scene::AlphaMode::Mask);
    EXPECT_FLOAT_EQ(t.alphaCutoff, 0.5f);

    // useSpecularWorkflow = 1, as Storm shades it: diffuseColor stays the base colour of a
    // non-metal whose F0 is specularColor.
    int swIndex = materialNamed(s, "/World/Looks/SpecularWorkflow");
    ASSERT_GE(swIndex, 0);
    const scene::Material& sw = s.materials[swIndex];
    EXPECT_TRUE(sw.specularWorkflow);
    EXPECT_FLOAT_EQ(sw.metallicFactor, 0.0f);
    EXPECT_EQ(glm::vec3(sw.baseColorFactor), glm::vec3(0.02f));
    EXPECT_EQ(sw.specularColor, glm::vec3(0.9f, 0.8f, 0.3f));
    EXPECT_FALSE(s.materials[materialNamed(s, "/World/Looks/Plastic")].specularWorkflow);
}

TEST(usdImport, CameraAndLights) {
    auto s = importUsd(sceneFile());
    ASSERT_EQ(s.cameras.size(), 1u);
    const auto& c = s.cameras[0];
    EXPECT_FLOAT_EQ(c.focalLength, 35);
    EXPECT_FLOAT_EQ(c.horizontalAperture, 36);
    EXPECT_FLOAT_EQ(c.verticalAperture, 24);
    EXPECT_FLOAT_EQ(c.nearClip, 0.1f);
    EXPECT_FLOAT_EQ(c.farClip, 100);
    EXPECT_EQ(c.worldTransform[3], glm::dvec4(0, 0, 5, 1));
    ASSERT_EQ(s.lights.size(), 3u);
    const auto& dome = s.lights[0];
    EXPECT_EQ(dome.type, scene::LightType::Dome);
    EXPECT_EQ(dome.textureFile,
              (test::testData() / "usd" / "import" / "textures" / "sky.exr").lexically_normal().string());
    EXPECT_EQ(dome.textureFormat, "latlong");
    EXPECT_FLOAT_EQ(dome.intensity, 2);
    EXPECT_FLOAT_EQ(dome.exposure, 1);
    EXPECT_EQ(dome.color, glm::vec3(1, 0.5f, 0.25f));
    EXPECT_NEAR(dome.worldTransform[1][2], 1.0, 1e-12);  // rotateX 90 sends +Y to +Z
    const auto& sun = s.lights[1];
    EXPECT_EQ(sun.type, scene::LightType::Distant);
    EXPECT_FLOAT_EQ(sun.angle, 1);  // legacy names without inputs:
    EXPECT_FLOAT_EQ(sun.intensity, 3);
    EXPECT_EQ(s.lights[2].type, scene::LightType::Sphere);
    EXPECT_FLOAT_EQ(s.lights[2].radius, 0.25f);
}

TEST(usdImport, GprimTessellationCounts) {
    auto cube = tessellateCube(2);
    EXPECT_EQ(cube.points.size(), 24u);
    EXPECT_EQ(cube.faceVertexCounts.size(), 6u);
    auto sphere = tessellateSphere(1);
    EXPECT_EQ(sphere.points.size(), static_cast<std::size_t>(2 + (kGprimStacks - 1) * kGprimSlices));
    EXPECT_EQ(sphere.faceVertexCounts.size(), static_cast<std::size_t>(kGprimStacks * kGprimSlices));
    auto cyl = tessellateCylinder(1, 2, 2);
    EXPECT_EQ(cyl.faceVertexCounts.size(), static_cast<std::size_t>(kGprimSlices + 2));
    EXPECT_EQ(cyl.points.size(), static_cast<std::size_t>(4 * kGprimSlices));
    auto cone = tessellateCone(1, 2, 2);
    EXPECT_EQ(cone.faceVertexCounts.size(), static_cast<std::size_t>(kGprimSlices + 1));
    auto capsule = tessellateCapsule(0.5, 1, 2);
    EXPECT_EQ(capsule.faceVertexCounts.size(), static_cast<std::size_t>((kGprimStacks + 1) * kGprimSlices));
    for (const scene::Mesh* m : {&cube, &sphere, &cyl, &cone, &capsule}) {
        EXPECT_EQ(m->subdivision.scheme, scene::SubdivisionScheme::None);
        EXPECT_EQ(m->normals.values.size(), m->points.size());
        std::size_t sum = 0;
        for (int c : m->faceVertexCounts) sum += c;
        EXPECT_EQ(sum, m->faceVertexIndices.size());
        for (int i : m->faceVertexIndices) EXPECT_LT(static_cast<std::size_t>(i), m->points.size());
    }
    // Sizes and axes: a unit-radius Z cylinder of height 2 spans z in [-1, 1]; an X one spans x.
    auto xcyl = tessellateCylinder(1, 4, 0);
    float maxX = 0;
    for (auto& p : xcyl.points) maxX = std::max(maxX, p.x);
    EXPECT_FLOAT_EQ(maxX, 2.0f);
    float maxC = 0;
    for (auto& p : cube.points) maxC = std::max(maxC, p.x);
    EXPECT_FLOAT_EQ(maxC, 1.0f);
}

TEST(usdImport, GprimsInScene) {
    auto s = importUsd(sceneFile());
    const scene::Mesh* ball = meshNamed(s, "/World/Ball");
    ASSERT_TRUE(ball);
    float r = 0;
    for (auto& p : ball->points) r = std::max(r, glm::length(p));
    EXPECT_NEAR(r, 2.0f, 1e-5f);
    EXPECT_TRUE(meshNamed(s, "/World/Can"));
    EXPECT_TRUE(meshNamed(s, "/World/Cone"));
    EXPECT_TRUE(meshNamed(s, "/World/Pill"));
    auto bounds = s.worldBounds();
    EXPECT_FALSE(bounds.empty());
}

TEST(usdImport, InvalidTopologyNamesThePrim) {
    expectTopologyError("[4]", "[0, 1, 2, 7]", "outside the 4 points");
    expectTopologyError("[4]", "[0, 1, 2]", "sum to 4");
    expectTopologyError("[2, 2]", "[0, 1, 2, 3]", "at least 3");
}

// Crate by its magic, whatever the extension; this one is only a bootstrap (usd_crate_test reads
// real ones).
TEST(usdImport, CorruptBinaryCrateIsRefused) {
    auto path = writeLayer("crate.usdc", std::string("PXR-USDC") + std::string(80, '\0'));
    try {
        importUsd(path);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("corrupt binary USD (crate) file"), std::string::npos) << e.what();
    }
    auto usd = writeLayer("crate.usd", std::string("PXR-USDC") + std::string(80, '\0'));
    EXPECT_THROW(importUsd(usd), InputError);
}

#include <sstream>

#include "formats/usd/inspect.h"

TEST(usdInspect, JsonListsPrimsMaterialsLightsAndBounds) {
    auto stage = Stage::open(sceneFile().string());
    nlohmann::json d = describeStage(*stage);
    EXPECT_EQ(d["upAxis"], "Z");
    EXPECT_EQ(d["metersPerUnit"], 1.0);
    bool sawQuad = false, sawHidden = false;
    for (auto& p : d["prims"]) {
        ASSERT_TRUE(p["path"].is_string());
        if (p["path"] == "/World/Quad") {
            sawQuad = true;
            EXPECT_EQ(p["type"], "Mesh");
            EXPECT_EQ(p["mesh"]["faces"], 2);
            EXPECT_EQ(p["mesh"]["vertices"], 6);
            EXPECT_EQ(p["mesh"]["scheme"], "loop");
            EXPECT_EQ(p["mesh"]["creases"], 1);
            EXPECT_EQ(p["material"], "/World/Looks/Plastic");
        }
        if (p["path"] == "/World/Hidden") {
            sawHidden = true;
            EXPECT_EQ(p["visibility"], "invisible");
            EXPECT_FALSE(p["drawn"].get<bool>());
        }
    }
    EXPECT_TRUE(sawQuad && sawHidden);
    bool plasticBound = false;
    for (auto& m : d["materials"])
        if (m["path"] == "/World/Looks/Plastic")
            for (auto& b : m["boundPrims"]) plasticBound |= b == "/World/Quad";
    EXPECT_TRUE(plasticBound);
    ASSERT_EQ(d["lights"].size(), 3u);
    EXPECT_EQ(d["lights"][0]["type"], "DomeLight");
    EXPECT_NE(d["lights"][0]["textureFile"].get<std::string>().find("sky.exr"), std::string::npos);
    EXPECT_EQ(d["cameras"].size(), 1u);
    EXPECT_FALSE(d["worldBounds"].is_null());

    std::ostringstream text;
    printInspect(sceneFile(), {}, false, text);
    EXPECT_NE(text.str().find("def Mesh Quad"), std::string::npos) << text.str();
    EXPECT_NE(text.str().find("DomeLight /World/Sky"), std::string::npos);
    std::ostringstream js;
    printInspect(sceneFile(), {}, true, js);
    EXPECT_EQ(nlohmann::json::parse(js.str())["upAxis"], "Z");
}

// Collection-based bindings (UsdShade): on one prim they beat its direct binding, a nearer direct
// binding beats an ancestor's collection, expandPrims reaches descendants, excludes and
// explicitOnly hold, and the preview purpose wins over all-purpose.
TEST(usdImport, CollectionBindingsFollowUsdShadeStrength) {
    auto path = writeLayer("collections.usda", R"(#usda 1.0
def Scope "Looks"
{
    def Material "Red" {}
    def Material "Blue" {}
    def Material "Green" {}
    def Material "Preview" {}
}
def Xform "World" (
    prepend apiSchemas = ["MaterialBindingAPI", "CollectionAPI:reds", "CollectionAPI:only"]
)
{
    rel collection:reds:includes = [</World/Group>, </World/Own>]
    rel collection:reds:excludes = </World/Group/Excluded>
    uniform token collection:only:expansionRule = "explicitOnly"
    rel collection:only:includes = </World/Shallow>
    rel material:binding:collection:reds = [</World.collection:reds>, </Looks/Red>]
    rel material:binding:collection:only = [</World.collection:only>, </Looks/Green>]
    rel material:binding = </Looks/Blue>

    def Xform "Group"
    {
        def Mesh "Inside" { int[] faceVertexCounts = [3]
            int[] faceVertexIndices = [0, 1, 2]
            point3f[] points = [(0,0,0), (1,0,0), (0,1,0)] }
        def Mesh "Excluded" { int[] faceVertexCounts = [3]
            int[] faceVertexIndices = [0, 1, 2]
            point3f[] points = [(0,0,0), (1,0,0), (0,1,0)] }
        def Mesh "Nearer" (prepend apiSchemas = ["MaterialBindingAPI"]) {
            rel material:binding = </Looks/Green>
            int[] faceVertexCounts = [3]
            int[] faceVertexIndices = [0, 1, 2]
            point3f[] points = [(0,0,0), (1,0,0), (0,1,0)] }
    }
    def Xform "Shallow"
    {
        def Mesh "Deep" { int[] faceVertexCounts = [3]
            int[] faceVertexIndices = [0, 1, 2]
            point3f[] points = [(0,0,0), (1,0,0), (0,1,0)] }
    }
    def Mesh "Own" (
        prepend apiSchemas = ["MaterialBindingAPI", "CollectionAPI:self"]
    ) {
        rel collection:self:includes = </World/Own>
        rel material:binding:collection:preview:self = [</World/Own.collection:self>, </Looks/Preview>]
        rel material:binding = </Looks/Blue>
        int[] faceVertexCounts = [3]
        int[] faceVertexIndices = [0, 1, 2]
        point3f[] points = [(0,0,0), (1,0,0), (0,1,0)] }
}
)");
    auto s = importUsd(path);
    auto boundTo = [&](const std::string& prim) {
        const scene::Instance* inst = instanceOf(s, prim);
        EXPECT_TRUE(inst) << prim;
        if (!inst) return std::string("?");
        int m = s.meshes[inst->mesh].material >= 0 ? s.meshes[inst->mesh].material : inst->materialOverride;
        return m >= 0 ? s.materials[m].name : std::string("none");
    };
    EXPECT_EQ(boundTo("/World/Group/Inside"), "/Looks/Red");     // expandPrims: a descendant of an include
    EXPECT_EQ(boundTo("/World/Group/Excluded"), "/Looks/Blue");  // excluded: the direct binding above
    EXPECT_EQ(boundTo("/World/Group/Nearer"), "/Looks/Green");   // its own direct binding is nearer
    EXPECT_EQ(boundTo("/World/Shallow/Deep"), "/Looks/Blue");    // explicitOnly: only Shallow itself
    EXPECT_EQ(boundTo("/World/Own"), "/Looks/Preview");          // own collection (preview) beats direct
}

TEST(usdImport, OpenUsdPreviewSurfaceTestBindsThroughACollection) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    auto file =
        assets / "usd" / "openusd" / "testUsdImagingGLPreviewSurface" / "testPreviewSurfaceTextureFallback.usda";
    if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is absent";
    auto s = importUsd(file);
    const scene::Instance* plane = instanceOf(s, "/Scene/Geom/Plane");
    ASSERT_TRUE(plane);
    int m = s.meshes[plane->mesh].material >= 0 ? s.meshes[plane->mesh].material : plane->materialOverride;
    ASSERT_GE(m, 0);
    EXPECT_EQ(s.materials[m].name, "/Scene/Looks/MainMaterial");
}

TEST(usdImport, AnUnsupportedCollectionIncludesNothingAndSaysSo) {
    auto path = writeLayer("expression.usda", R"(#usda 1.0
def Material "Red" {}
def Xform "World" (prepend apiSchemas = ["MaterialBindingAPI", "CollectionAPI:expr"])
{
    pathExpression collection:expr:membershipExpression = "/World/*"
    rel material:binding:collection:expr = [</World.collection:expr>, </Red>]
    def Mesh "M" { int[] faceVertexCounts = [3]
        int[] faceVertexIndices = [0, 1, 2]
        point3f[] points = [(0,0,0), (1,0,0), (0,1,0)] }
}
)");
    scene::Scene s = importUsd(path);
    const scene::Instance* m = instanceOf(s, "/World/M");
    ASSERT_TRUE(m);
    EXPECT_EQ(m->materialOverride, -1);
    bool warned = false;
    for (const auto& w : s.warnings) warned = warned || w.find("membershipExpression") != std::string::npos;
    EXPECT_TRUE(warned);
}
