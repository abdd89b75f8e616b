// The Import/Subdivide artifact format: every field round-trips; damage throws, never reads out
// of range.
#include "formats/scene_codec.h"
#include "stages/import/import_scene.h"

#include <gtest/gtest.h>

namespace heliograph::scene {
namespace {

scene::Scene sample() {
    scene::Scene s;
    s.sourcePath = "x.usda";
    s.upAxis = scene::UpAxis::Z;
    scene::Mesh m;
    m.name = "/World/Cage";
    m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    m.faceVertexCounts = {4};
    m.faceVertexIndices = {0, 1, 2, 3};
    m.st.values = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    m.st.indices = {0, 1, 2, 3};
    m.st.interpolation = scene::Interpolation::FaceVarying;
    m.subdivision.creaseIndices = {0, 1};
    m.subdivision.creaseLengths = {2};
    m.subdivision.creaseSharpnesses = {3.5f};
    m.subsets.push_back({"left", {0}, 0});
    m.material = 0;
    s.meshes.push_back(m);
    scene::Material mat;
    mat.name = "Gold";
    mat.baseColorFactor = {1.0f, 0.766f, 0.336f, 1.0f};
    mat.metallicFactor = 1.0f;
    mat.normalTexture.path = "n.png";
    mat.baseColorTexture.bytes = {1, 2, 3};
    mat.baseColorTexture.colorSpace = "acescg";
    s.materials.push_back(mat);
    s.instances.push_back({"/World/Cage", 0, glm::dmat4(2.0), -1});
    scene::Light l;
    l.type = scene::LightType::Dome;
    l.textureFile = "studio.hdr";
    l.intensity = 2.5f;
    s.lights.push_back(l);
    s.cameras.push_back({});
    s.warnings = {"a warning"};
    return s;
}

TEST(SceneCodec, RoundTripsEveryField) {
    scene::Scene s = sample();
    auto bytes = encodeScene(s);
    scene::Scene d = decodeScene(bytes);
    EXPECT_EQ(encodeScene(d), bytes);
    EXPECT_EQ(d.meshes[0].subdivision.creaseSharpnesses[0], 3.5f);
    EXPECT_EQ(d.materials[0].baseColorTexture.bytes, (std::vector<std::uint8_t>{1, 2, 3}));
    EXPECT_EQ(d.materials[0].baseColorTexture.colorSpace, "acescg");
    EXPECT_EQ(d.lights[0].textureFile, "studio.hdr");
    EXPECT_EQ(d.instances[0].worldTransform[0][0], 2.0);
    EXPECT_EQ(d.warnings, s.warnings);
}

TEST(SceneCodec, TruncationAndGarbageThrow) {
    auto bytes = encodeScene(sample());
    for (std::size_t n : {std::size_t(0), std::size_t(7), bytes.size() / 2, bytes.size() - 1}) {
        std::vector<std::uint8_t> cut(bytes.begin(), bytes.begin() + n);
        EXPECT_THROW(decodeScene(cut), std::runtime_error) << n;
    }
    auto extra = bytes;
    extra.push_back(0);
    EXPECT_THROW(decodeScene(extra), std::runtime_error);
}

TEST(SceneCodec, RoundTripsAnImportedUsdScene) {
    scene::Scene s = import::importScene(HELIOGRAPH_SOURCE_DIR "/examples/showroom/spheres.usda");
    auto bytes = encodeScene(s);
    EXPECT_EQ(encodeScene(decodeScene(bytes)), bytes);
}

}  // namespace
}  // namespace heliograph::scene
