// The asset root: a USD scene may read layers and textures only inside it (the root layer's
// directory, or --asset-root), so `@../../../../etc/passwd@` is refused at the arc or attribute
// that names it, unless --allow-outside-root. A texture that is merely missing is not an error:
// the material keeps its factor and inspect says so.
#include "tests/robustness/bad_files.h"
#include "tests/robustness/refusal.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>

namespace heliograph::robustness {
namespace {

namespace fs = std::filesystem;

const std::string kMesh =
    "def Mesh \"M\" (\n    prepend apiSchemas = [\"MaterialBindingAPI\"]\n) {\n"
    "    point3f[] points = [(0,0,0), (1,0,0), (0,1,0)]\n    int[] faceVertexCounts = [3]\n"
    "    int[] faceVertexIndices = [0, 1, 2]\n    uniform token subdivisionScheme = \"none\"\n"
    "    rel material:binding = </Mat>\n}\n";

std::string texturedScene(const std::string& file) {
    return usda(kMesh +
                "def Material \"Mat\" {\n    token outputs:surface.connect = </Mat/PBR.outputs:surface>\n"
                "    def Shader \"PBR\" {\n        uniform token info:id = \"UsdPreviewSurface\"\n"
                "        color3f inputs:diffuseColor = (0.8, 0.2, 0.1)\n"
                "        color3f inputs:diffuseColor.connect = </Mat/Tex.outputs:rgb>\n"
                "        token outputs:surface\n    }\n"
                "    def Shader \"Tex\" {\n        uniform token info:id = \"UsdUVTexture\"\n"
                "        asset inputs:file = @" + file + "@\n        float3 outputs:rgb\n    }\n}\n");
}

// A scene in <scratch>/assets/scene.usda, with a valid layer outside it at <scratch>/outside.usda.
struct Layout {
    fs::path dir = test::scratchDir();
    fs::path assets = dir / "assets";
    fs::path scene = assets / "scene.usda";
    Layout() {
        fs::create_directories(assets);
        writeBytes(dir / "outside.usda", usda("def \"A\" {\n    float secret = 42\n}\n"));
    }
    void write(const std::string& text) const { writeBytes(scene, text); }
};

Diagnostic expectOutsideRoot(const Layout& l, const std::vector<std::string>& extra = {}) {
    Diagnostic d = expectInspectRefuses(l.scene, Location::Required, extra);
    EXPECT_NE(d.message.find("outside the asset root"), std::string::npos) << d.message;
    return d;
}

TEST(AssetRoot, ReferenceToEtcPasswdIsRefused) {
    Layout l;
    l.write(usda("def \"A\" (\n    references = @../../../../../../../../etc/passwd@\n) {\n}\n"));
    Diagnostic d = expectOutsideRoot(l);
    EXPECT_EQ(d.line, 3);
    EXPECT_NE(d.message.find("--allow-outside-root"), std::string::npos) << d.message;
}

TEST(AssetRoot, AbsolutePathIsRefused) {
    Layout l;
    l.write(usda("def \"A\" (\n    references = @/etc/passwd@\n) {\n}\n"));
    expectOutsideRoot(l);
}

TEST(AssetRoot, SublayerPayloadAndInheritedReferenceAreRefused) {
    Layout l;
    l.write("#usda 1.0\n(\n    subLayers = [@../outside.usda@]\n)\n");
    expectOutsideRoot(l);
    l.write(usda("def \"A\" (\n    payload = @../outside.usda@</A>\n) {\n}\n"));
    expectOutsideRoot(l);
    // A layer inside the root whose own reference climbs out is refused at that layer.
    writeBytes(l.assets / "inner.usda", usda("def \"A\" (\n    references = @../outside.usda@</A>\n) {\n}\n"));
    l.write(usda("def \"A\" (\n    references = @inner.usda@</A>\n) {\n}\n"));
    Diagnostic d = expectInspectRefuses(l.scene, Location::Required, {}, l.assets / "inner.usda");
    EXPECT_NE(d.message.find("outside the asset root"), std::string::npos) << d.message;
}

TEST(AssetRoot, DotDotThatStaysInsideIsFine) {
    Layout l;
    fs::create_directories(l.assets / "sub");
    writeBytes(l.assets / "sub" / "a.usda", usda("def \"A\" {\n}\n"));
    l.write(usda("def \"A\" (\n    references = @sub/../sub/./a.usda@</A>\n) {\n}\n"));
    RunResult r = runHeliograph({"inspect", l.scene.string()});
    EXPECT_EQ(r.status, 0) << describe(r);
}

TEST(AssetRoot, TextureOutsideIsRefusedAtTheAttribute) {
    Layout l;
    writeBytes(l.dir / "secret.png", "not really a png");
    l.write(texturedScene("../secret.png"));
    Diagnostic d = expectOutsideRoot(l);
    EXPECT_EQ(d.line, 21) << d.message;  // the inputs:file line
}

TEST(AssetRoot, DomeLightTextureOutsideIsRefused) {
    Layout l;
    l.write(usda("def DomeLight \"Sky\" {\n    asset inputs:texture:file = @../../sky.exr@\n}\n"));
    Diagnostic d = expectOutsideRoot(l);
    EXPECT_EQ(d.line, 3) << d.message;
}

TEST(AssetRoot, UsdzMemberClimbingOutOfThePackageIsRefused) {
    Layout l;
    const fs::path pkg = l.assets / "scene.usdz";
    writeBytes(pkg, usdzArchive({{"root.usda", usda("def \"A\" (\n    references = @../../outside.usda@</A>\n) {\n}\n")}}));
    Diagnostic d = expectInspectRefuses(pkg, Location::Required);
    EXPECT_NE(d.message.find("outside the asset root"), std::string::npos) << d.message;
}

TEST(AssetRoot, AllowOutsideRootReadsIt) {
    Layout l;
    l.write(usda("def \"A\" (\n    references = @../outside.usda@</A>\n) {\n}\n"));
    expectOutsideRoot(l);
    RunResult r = runHeliograph({"inspect", "--json", "--allow-outside-root", l.scene.string()});
    EXPECT_EQ(r.status, 0) << describe(r);
    EXPECT_EQ(r.err, "");
    // With the flag, /etc/passwd is read and refused for what it is: not a usda layer.
    l.write(usda("def \"A\" (\n    references = @../../../../../../../../etc/passwd@\n) {\n}\n"));
    r = runHeliograph({"inspect", "--allow-outside-root", l.scene.string()});
    EXPECT_EQ(r.status, 2) << describe(r);
    EXPECT_EQ(r.err.find("outside the asset root"), std::string::npos) << describe(r);
}

TEST(AssetRoot, AssetRootOptionWidensIt) {
    Layout l;
    l.write(usda("def \"A\" (\n    references = @../outside.usda@</A>\n) {\n}\n"));
    RunResult r = runHeliograph({"inspect", "--asset-root", l.dir.string(), l.scene.string()});
    EXPECT_EQ(r.status, 0) << describe(r);
    // ... and can narrow it: a root below the scene refuses even its siblings.
    writeBytes(l.assets / "sibling.usda", usda("def \"A\" {\n}\n"));
    fs::create_directories(l.assets / "narrow");
    l.write(usda("def \"A\" (\n    references = @sibling.usda@</A>\n) {\n}\n"));
    expectOutsideRoot(l, {"--asset-root", (l.assets / "narrow").string()});
}

TEST(AssetRoot, MissingTextureFallsBackWithAWarning) {
    Layout l;
    l.write(texturedScene("textures/missing.png"));
    RunResult r = runHeliograph({"inspect", l.scene.string()});
    EXPECT_EQ(r.status, 0) << describe(r);
    EXPECT_NE((r.out + r.err).find("not found; using the fallback"), std::string::npos) << describe(r);
    RunResult j = runHeliograph({"inspect", "--json", l.scene.string()});
    EXPECT_EQ(j.status, 0) << describe(j);
    EXPECT_NE(j.out.find("missing.png not found; using the fallback"), std::string::npos) << describe(j);
}

TEST(AssetRoot, MissingDomeTextureIsAWarning) {
    Layout l;
    l.write(usda("def DomeLight \"Sky\" {\n    asset inputs:texture:file = @sky/missing.exr@\n}\n"));
    RunResult r = runHeliograph({"inspect", l.scene.string()});
    EXPECT_EQ(r.status, 0) << describe(r);
    EXPECT_NE((r.out + r.err).find("not found"), std::string::npos) << describe(r);
}

}  // namespace
}  // namespace heliograph::robustness

namespace heliograph::robustness {
namespace {

// glTF buffers and images follow the same rule: a uri climbing out of the file's directory is
// refused before tinygltf reads a byte of it, unless --allow-outside-root.
TEST(AssetRoot, GltfBufferOutsideIsRefused) {
    Layout l;
    const float tri[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    writeBytes(l.dir / "buf.bin", std::string(reinterpret_cast<const char*>(tri), sizeof tri));
    fs::path gltf = l.assets / "escape.gltf";
    writeBytes(gltf, R"({"asset":{"version":"2.0"},"buffers":[{"uri":"../buf.bin","byteLength":36}],
"bufferViews":[{"buffer":0,"byteLength":36}],
"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}],"scene":0})");
    Diagnostic d = expectInspectRefuses(gltf);
    EXPECT_NE(d.message.find("outside the asset root"), std::string::npos) << d.message;
    RunResult r = runHeliograph({"inspect", "--allow-outside-root", gltf.string()});
    EXPECT_EQ(r.status, 0) << describe(r);
}

}  // namespace
}  // namespace heliograph::robustness
