#include "formats/gltf/gltf_import.h"

#include "pipeline/core/error.h"
#include "stages/subdivide/refine.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>

namespace heliograph::gltf {
namespace {

namespace fs = std::filesystem;

// ---- A tiny glb writer for hand-made (and deliberately broken) files -------------------------

std::vector<std::uint8_t> glbBytes(std::string json, std::vector<std::uint8_t> bin) {
    while (json.size() % 4) json += ' ';
    while (bin.size() % 4) bin.push_back(0);
    std::vector<std::uint8_t> out;
    auto u32 = [&](std::uint32_t v) {
        for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
    };
    const std::uint32_t total = 12 + 8 + static_cast<std::uint32_t>(json.size()) + (bin.empty() ? 0 : 8 + static_cast<std::uint32_t>(bin.size()));
    u32(0x46546C67);  // "glTF"
    u32(2);
    u32(total);
    u32(static_cast<std::uint32_t>(json.size()));
    u32(0x4E4F534A);  // JSON
    out.insert(out.end(), json.begin(), json.end());
    if (!bin.empty()) {
        u32(static_cast<std::uint32_t>(bin.size()));
        u32(0x004E4942);  // BIN
        out.insert(out.end(), bin.begin(), bin.end());
    }
    return out;
}

fs::path writeFile(const std::string& name, const std::vector<std::uint8_t>& bytes) {
    const fs::path p = test::scratchDir() / name;
    std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    return p;
}

// Binary payload: 4 positions of a unit square in z = 0 (48 bytes at 0), 6 ushort indices
// (12 bytes at 48), 4 rgba8 colours (16 bytes at 60).
std::vector<std::uint8_t> squareBin(std::vector<std::uint16_t> indices = {0, 1, 2, 0, 2, 3}) {
    const float pos[12] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    std::vector<std::uint8_t> b(76, 0);
    std::memcpy(b.data(), pos, 48);
    std::memcpy(b.data() + 48, indices.data(), std::min<std::size_t>(indices.size(), 6) * 2);
    const std::uint8_t col[16] = {255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 0, 255, 255, 255, 255};
    std::memcpy(b.data() + 60, col, 16);
    return b;
}

// A one-node, one-primitive document over squareBin(); the pieces tests vary are parameters.
std::string squareJson(const std::string& primitive = R"("attributes":{"POSITION":0},"indices":1)",
                       const std::string& accessors =
                           R"({"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"},
                              {"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"},
                              {"bufferView":2,"componentType":5121,"normalized":true,"count":4,"type":"VEC4"})",
                       const std::string& views =
                           R"({"buffer":0,"byteOffset":0,"byteLength":48},
                              {"buffer":0,"byteOffset":48,"byteLength":12},
                              {"buffer":0,"byteOffset":60,"byteLength":16})",
                       const std::string& nodes = R"([{"mesh":0}])") {
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":)" + nodes +
           R"(,"meshes":[{"primitives":[{)" + primitive + R"(}]}],"accessors":[)" + accessors +
           R"(],"bufferViews":[)" + views + R"(],"buffers":[{"byteLength":76}]})";
}

void expectInputError(const fs::path& file, const std::string& hint) {
    try {
        importGltf(file);
        ADD_FAILURE() << hint << ": no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().file, file.string()) << hint;
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << hint;
    } catch (const std::exception& e) {
        ADD_FAILURE() << hint << ": not an InputError: " << e.what();
    }
}

std::size_t triangles(const scene::Scene& s) {
    std::size_t n = 0;
    for (const scene::Mesh& m : s.meshes) n += m.faceVertexCounts.size();
    return n;
}

// ---- Shared sample assets --------------------------------------------------------------------

TEST(gltfImport, EverySharedAssetImportsAndTriangulates) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    int files = 0;
    for (const auto& e : fs::recursive_directory_iterator(assets / "gltf")) {
        const std::string ext = e.path().extension().string();
        if (ext != ".gltf" && ext != ".glb") continue;
        ++files;
        SCOPED_TRACE(e.path().string());
        const scene::Scene s = importGltf(e.path());
        EXPECT_EQ(s.upAxis, scene::UpAxis::Y);
        EXPECT_EQ(s.metersPerUnit, 1.0);
        EXPECT_FALSE(s.meshes.empty());
        EXPECT_FALSE(s.instances.empty());
        for (const scene::Instance& i : s.instances) {
            ASSERT_GE(i.mesh, 0);
            ASSERT_LT(i.mesh, static_cast<int>(s.meshes.size()));
        }
        for (const scene::Mesh& m : s.meshes) {
            ASSERT_GE(m.material, 0);
            ASSERT_LT(m.material, static_cast<int>(s.materials.size()));
            EXPECT_EQ(m.subdivision.scheme, scene::SubdivisionScheme::None);
            const scene::TriangleMesh t = subdivide::refineMesh(m, 0);
            EXPECT_EQ(t.indices.size(), m.faceVertexIndices.size());
        }
        EXPECT_FALSE(s.worldBounds().empty());
    }
    EXPECT_GE(files, 1);
}

TEST(gltfImport, Box) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    const scene::Scene s = importGltf(assets / "gltf/Box/glTF-Binary/Box.glb");
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(triangles(s), 12u);
    EXPECT_EQ(s.meshes[0].points.size(), 24u);
    EXPECT_EQ(s.meshes[0].normals.values.size(), 24u);
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].name, "Red");
    EXPECT_NEAR(s.materials[0].baseColorFactor.r, 0.8f, 1e-6f);
    EXPECT_EQ(s.materials[0].metallicFactor, 0.0f);
    EXPECT_EQ(s.materials[0].roughnessFactor, 1.0f);  // glTF's default, not the scene model's
    ASSERT_EQ(s.instances.size(), 1u);
    // The root's (column-major) matrix turns the Z-up mesh Y-up: local +Z lands on world +Y.
    const glm::dvec4 z = s.instances[0].worldTransform * glm::dvec4(0, 0, 1, 0);
    EXPECT_NEAR(z.y, 1.0, 1e-12);
    const scene::TriangleMesh t = subdivide::refineMesh(s.meshes[0], 2);
    EXPECT_EQ(t.positions.size(), 24u);
    EXPECT_EQ(t.indices.size(), 36u);
}

TEST(gltfImport, MetalRoughSpheresNoTextures) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    const scene::Scene s = importGltf(assets / "gltf/MetalRoughSpheresNoTextures/glTF-Binary/MetalRoughSpheresNoTextures.glb");
    // 102 meshes with 123 primitives in all; 98 materials, and 25 label primitives without one
    // draw with the glTF default material.
    EXPECT_EQ(s.meshes.size(), 123u);
    EXPECT_EQ(s.instances.size(), 123u);
    ASSERT_EQ(s.materials.size(), 99u);
    EXPECT_EQ(s.materials.back().name, "gltf:default");
    EXPECT_EQ(triangles(s), 1040409u);
    EXPECT_EQ(s.materials[0].name, "mat_0");
    EXPECT_EQ(s.materials[0].roughnessFactor, 0.0f);
    EXPECT_NEAR(s.materials[1].roughnessFactor, 1.0f / 6.0f, 1e-6f);
    int defaults = 0;
    for (const scene::Mesh& m : s.meshes) defaults += m.material == 98;
    EXPECT_EQ(defaults, 25);
}

TEST(gltfImport, BoxTexturedHasItsBaseColorTexture) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    const scene::Scene s = importGltf(assets / "gltf/BoxTextured/glTF-Binary/BoxTextured.glb");
    ASSERT_EQ(s.materials.size(), 1u);
    const scene::TextureRef& t = s.materials[0].baseColorTexture;
    ASSERT_TRUE(t.valid());
    EXPECT_TRUE(t.srgb);
    EXPECT_EQ(t.channel, -1);
    EXPECT_EQ(t.mimeType, "image/png");
    ASSERT_GE(t.bytes.size(), 8u);
    EXPECT_EQ(std::memcmp(t.bytes.data(), "\x89PNG", 4), 0);
    EXPECT_EQ(t.wrapS, scene::Wrap::Repeat);
    EXPECT_FALSE(s.materials[0].normalTexture.valid());
    const scene::Mesh& m = s.meshes[0];
    ASSERT_EQ(m.st.values.size(), m.points.size());
}

TEST(gltfImport, ExternalTexturesResolveToFiles) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    const fs::path file = assets / "gltf/WaterBottle/glTF/WaterBottle.gltf";
    const scene::Scene s = importGltf(file);
    ASSERT_EQ(s.materials.size(), 1u);
    const scene::Material& m = s.materials[0];
    for (const scene::TextureRef* t : {&m.baseColorTexture, &m.metallicTexture, &m.roughnessTexture, &m.normalTexture,
                                       &m.occlusionTexture, &m.emissiveTexture}) {
        ASSERT_TRUE(t->valid());
        EXPECT_TRUE(t->bytes.empty());
        EXPECT_TRUE(fs::is_regular_file(t->path)) << t->path;
    }
    EXPECT_EQ(fs::path(m.baseColorTexture.path).filename(), "WaterBottle_baseColor.png");
    EXPECT_TRUE(m.baseColorTexture.srgb);
    EXPECT_TRUE(m.emissiveTexture.srgb);
    EXPECT_FALSE(m.normalTexture.srgb);
    EXPECT_EQ(m.metallicTexture.channel, 2);
    EXPECT_EQ(m.roughnessTexture.channel, 1);
    EXPECT_EQ(m.occlusionTexture.channel, 0);
    EXPECT_EQ(m.metallicTexture.path, m.roughnessTexture.path);
    ASSERT_FALSE(s.meshes[0].tangents.values.empty());
}

// ---- The hand-written file: material extensions, lights, cameras ----------------------------

TEST(gltfImport, TextureTransformAndExtensions) {
    const scene::Scene s = importGltf(test::testData() / "gltf/texture_transform.gltf");
    ASSERT_EQ(s.materials.size(), 1u);
    const scene::Material& m = s.materials[0];
    EXPECT_EQ(m.name, "Transformed");
    EXPECT_EQ(m.baseColorFactor, glm::vec4(0.5f, 0.25f, 1.0f, 0.8f));
    EXPECT_NEAR(m.metallicFactor, 0.3f, 1e-6f);
    EXPECT_NEAR(m.roughnessFactor, 0.7f, 1e-6f);
    EXPECT_EQ(m.emissiveFactor, glm::vec3(1.0f, 0.5f, 0.25f));
    EXPECT_EQ(m.emissiveStrength, 4.0f);
    EXPECT_NEAR(m.normalScale, 0.6f, 1e-6f);
    EXPECT_NEAR(m.occlusionStrength, 0.4f, 1e-6f);
    EXPECT_EQ(m.alphaMode, scene::AlphaMode::Mask);
    EXPECT_NEAR(m.alphaCutoff, 0.3f, 1e-6f);
    EXPECT_TRUE(m.doubleSided);

    const scene::TextureRef& t = m.baseColorTexture;
    ASSERT_TRUE(t.valid());
    EXPECT_EQ(t.mimeType, "image/png");  // from the data URI
    EXPECT_EQ(std::memcmp(t.bytes.data(), "\x89PNG", 4), 0);
    EXPECT_EQ(t.uvSet, 1);  // KHR_texture_transform's texCoord override
    EXPECT_EQ(t.wrapS, scene::Wrap::Clamp);
    EXPECT_EQ(t.wrapT, scene::Wrap::Mirror);
    EXPECT_EQ(m.emissiveTexture.uvSet, 0);
    EXPECT_EQ(m.emissiveTexture.transform.offset, glm::vec2(0.0f));  // identity stays identity
    EXPECT_EQ(m.emissiveTexture.transform.scale, glm::vec2(1.0f));

    // The transform, applied to flipped uvs, must land where glTF's lands on glTF uvs.
    const float rot = 0.3f;
    const glm::vec2 off(0.5f, 0.25f), scl(2.0f, 3.0f);
    EXPECT_NEAR(t.transform.rotation, rot, 1e-6f);
    EXPECT_EQ(t.transform.scale, scl);
    for (glm::vec2 g : {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(0.25f, 0.75f)}) {
        // glTF: uv' = T R S uv with R = [cos sin; -sin cos] (rows), in glTF's v-down space.
        const glm::vec2 sg = g * scl;
        const glm::vec2 gOut = off + glm::vec2(std::cos(rot) * sg.x + std::sin(rot) * sg.y,
                                               -std::sin(rot) * sg.x + std::cos(rot) * sg.y);
        // Scene: the same point with v flipped, counter-clockwise R, the converted offset.
        const glm::vec2 f(g.x, 1.0f - g.y);
        const glm::vec2 sf = f * t.transform.scale;
        const float r = t.transform.rotation;
        const glm::vec2 fOut = t.transform.offset + glm::vec2(std::cos(r) * sf.x - std::sin(r) * sf.y,
                                                              std::sin(r) * sf.x + std::cos(r) * sf.y);
        EXPECT_NEAR(fOut.x, gOut.x, 1e-5f);
        EXPECT_NEAR(fOut.y, 1.0f - gOut.y, 1e-5f);
    }

    // Geometry: v flipped, and the instance carries Root's translate times Tri's scale.
    ASSERT_EQ(s.meshes.size(), 1u);
    const scene::Mesh& mesh = s.meshes[0];
    EXPECT_EQ(mesh.name, "mesh[0]/primitive[0]");
    ASSERT_EQ(mesh.st.values.size(), 3u);
    EXPECT_EQ(mesh.st.values[0], glm::vec2(0, 1));
    EXPECT_EQ(mesh.st.values[2], glm::vec2(0, 0));
    EXPECT_TRUE(mesh.doubleSided);
    ASSERT_EQ(s.instances.size(), 1u);
    EXPECT_EQ(s.instances[0].path, "/Root/Tri/primitive[0]");
    const glm::dvec4 p = s.instances[0].worldTransform * glm::dvec4(1, 0, 0, 1);
    EXPECT_NEAR(p.x, 3.0, 1e-12);
    EXPECT_NEAR(p.y, 2.0, 1e-12);
    EXPECT_NEAR(p.z, 3.0, 1e-12);

    ASSERT_EQ(s.lights.size(), 1u);
    const scene::Light& l = s.lights[0];
    EXPECT_EQ(l.type, scene::LightType::Spot);
    EXPECT_EQ(l.name, "SpotLight");
    EXPECT_EQ(l.intensity, 12.5f);
    EXPECT_EQ(l.range, 20.0f);
    EXPECT_NEAR(l.innerConeAngle, 0.2f, 1e-6f);
    EXPECT_NEAR(l.outerConeAngle, 0.6f, 1e-6f);
    EXPECT_NEAR(l.color.g, 0.9f, 1e-6f);
    const glm::dvec4 lp = l.worldTransform * glm::dvec4(0, 0, 0, 1);
    EXPECT_NEAR(lp.y, 5.0, 1e-9);
    const glm::dvec4 dir = l.worldTransform * glm::dvec4(0, 0, -1, 0);  // rotated -90° about X: shines down
    EXPECT_NEAR(dir.y, -1.0, 1e-6);

    ASSERT_EQ(s.cameras.size(), 1u);
    const scene::Camera& c = s.cameras[0];
    EXPECT_TRUE(c.perspective);
    EXPECT_NEAR(c.verticalFov(), 0.8f, 1e-6f);
    EXPECT_NEAR(c.horizontalAperture / c.verticalAperture, 1.5f, 1e-6f);
    EXPECT_NEAR(c.nearClip, 0.1f, 1e-7f);
    EXPECT_EQ(c.farClip, 100.0f);
    EXPECT_NEAR((c.worldTransform * glm::dvec4(0, 0, 0, 1)).z, 10.0, 1e-12);
}

// ---- Hand-made glb files ---------------------------------------------------------------------

TEST(gltfImport, MinimalGlbWithColoursAndDefaultMaterial) {
    const fs::path f = writeFile("square.glb", glbBytes(squareJson(R"("attributes":{"POSITION":0,"COLOR_0":2},"indices":1)"), squareBin()));
    const scene::Scene s = importGltf(f);
    ASSERT_EQ(s.meshes.size(), 1u);
    const scene::Mesh& m = s.meshes[0];
    EXPECT_EQ(m.faceVertexCounts, std::vector<int>(2, 3));
    EXPECT_EQ(m.faceVertexIndices, (std::vector<int>{0, 1, 2, 0, 2, 3}));
    ASSERT_EQ(m.displayColor.values.size(), 4u);
    EXPECT_EQ(m.displayColor.values[0], glm::vec3(1, 0, 0));
    ASSERT_EQ(m.displayOpacity.values.size(), 4u);
    EXPECT_NEAR(m.displayOpacity.values[1], 128.0f / 255.0f, 1e-6f);
    ASSERT_EQ(s.materials.size(), 1u);  // the default, made on demand
    EXPECT_EQ(s.materials[0].baseColorFactor, glm::vec4(1.0f));
    EXPECT_EQ(s.materials[0].metallicFactor, 1.0f);
    EXPECT_EQ(m.material, 0);
    const scene::TriangleMesh t = subdivide::refineMesh(m, 0);
    ASSERT_EQ(t.colors.size(), 6u);  // faceted: each triangle has its own corners
    bool seen = false;
    for (const glm::vec4& c : t.colors) seen |= std::fabs(c.a - 128.0f / 255.0f) < 1e-6f;
    EXPECT_TRUE(seen);
    for (const glm::vec3& n : t.normals) EXPECT_NEAR(n.z, 1.0f, 1e-6f);  // faceted, counter-clockwise
}

TEST(gltfImport, StripsAndFansBecomeTriangles) {
    // Strip 0 1 3 2 over the square and fan 0 1 2 3: two counter-clockwise triangles each.
    for (const auto& [mode, order] : {std::pair{5, std::vector<std::uint16_t>{0, 1, 3, 2}},
                                      std::pair{6, std::vector<std::uint16_t>{0, 1, 2, 3}}}) {
        const std::string accessors = R"({"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"},
                                         {"bufferView":1,"componentType":5123,"count":4,"type":"SCALAR"})";
        const fs::path f = writeFile("strip.glb", glbBytes(squareJson(R"("attributes":{"POSITION":0},"indices":1,"mode":)" +
                                                                          std::to_string(mode), accessors),
                                                           squareBin(order)));
        const scene::Scene s = importGltf(f);
        ASSERT_EQ(s.meshes.size(), 1u);
        const scene::Mesh& m = s.meshes[0];
        ASSERT_EQ(m.faceVertexCounts.size(), 2u) << "mode " << mode;
        for (std::size_t k = 0; k < m.faceVertexIndices.size(); k += 3) {
            const glm::vec3 a = m.points[m.faceVertexIndices[k]], b = m.points[m.faceVertexIndices[k + 1]],
                            c = m.points[m.faceVertexIndices[k + 2]];
            EXPECT_GT(glm::cross(b - a, c - a).z, 0.0f) << "mode " << mode;
        }
    }
}

TEST(gltfImport, PointsAndLinesAreSkippedWithAWarning) {
    const fs::path f = writeFile("lines.glb", glbBytes(squareJson(R"("attributes":{"POSITION":0},"mode":1)"), squareBin()));
    const scene::Scene s = importGltf(f);
    EXPECT_TRUE(s.meshes.empty());
    EXPECT_TRUE(s.instances.empty());
    ASSERT_FALSE(s.warnings.empty());
    EXPECT_NE(s.warnings[0].find("lines"), std::string::npos);
}

TEST(gltfImport, SparseAccessorsApply) {
    // Base positions from view 0; sparse: index 2 (ubyte in view 1's first byte... use the
    // colour bytes as a one-byte index 255? no: a dedicated layout) — index 3 replaced by (5,5,5).
    std::vector<std::uint8_t> bin = squareBin();
    const float repl[3] = {5, 5, 5};
    const std::size_t at = bin.size();
    bin.resize(at + 4 + 12);
    bin[at] = 3;
    std::memcpy(bin.data() + at + 4, repl, 12);
    const std::string accessors =
        R"({"bufferView":0,"componentType":5126,"count":4,"type":"VEC3",
            "sparse":{"count":1,"indices":{"bufferView":3,"componentType":5121},"values":{"bufferView":4}}},
           {"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"})";
    const std::string views = R"({"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":12},
                                 {"buffer":0,"byteOffset":60,"byteLength":16},{"buffer":0,"byteOffset":76,"byteLength":1},
                                 {"buffer":0,"byteOffset":80,"byteLength":12})";
    std::string json = squareJson(R"("attributes":{"POSITION":0},"indices":1)", accessors, views);
    json.replace(json.find(R"("byteLength":76})"), 16, R"("byteLength":92})");
    const scene::Scene s = importGltf(writeFile("sparse.glb", glbBytes(json, bin)));
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.meshes[0].points[3], glm::vec3(5, 5, 5));
    EXPECT_EQ(s.meshes[0].points[1], glm::vec3(1, 0, 0));
}

TEST(gltfImport, NodeCyclesTerminate) {
    const fs::path f = writeFile("cycle.glb", glbBytes(squareJson(R"("attributes":{"POSITION":0},"indices":1)",
                                                                  R"({"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"},
                                                                     {"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"})",
                                                                  R"({"buffer":0,"byteOffset":0,"byteLength":48},
                                                                     {"buffer":0,"byteOffset":48,"byteLength":12})",
                                                                  R"([{"mesh":0,"children":[1]},{"mesh":0,"children":[0]}])"),
                                                       squareBin()));
    try {
        const scene::Scene s = importGltf(f);
        EXPECT_EQ(s.instances.size(), 2u);
    } catch (const InputError&) {
        // tinygltf may reject the cycle itself; either way the import ends.
    }
}

TEST(gltfImport, CorruptFilesAreInputErrors) {
    const std::vector<std::uint8_t> good = glbBytes(squareJson(), squareBin());
    ASSERT_NO_THROW(importGltf(writeFile("good.glb", good)));

    std::vector<std::uint8_t> b = good;
    b[12] = 0xff;  // JSON chunk length past the end
    b[13] = 0xff;
    expectInputError(writeFile("chunk_length.glb", b), "bad JSON chunk length");
    b = good;
    b[8] = static_cast<std::uint8_t>(b[8] + 40);  // total length past the file
    expectInputError(writeFile("total_length.glb", b), "bad total length");
    b = good;
    const std::size_t binHeader = 20 + (b[12] | (b[13] << 8));
    b[binHeader] = 0xf0;  // BIN chunk length past the end
    expectInputError(writeFile("bin_length.glb", b), "bad BIN chunk length");
    for (std::size_t cut : {std::size_t(0), std::size_t(7), std::size_t(30), good.size() / 2, good.size() - 4}) {
        b.assign(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(cut));
        expectInputError(writeFile("truncated.glb", b), "truncated at " + std::to_string(cut));
    }
    b = good;
    b[binHeader] = static_cast<std::uint8_t>(b[binHeader] + 8);  // BIN length counts its own 8-byte header
    b.resize(b.size() + 8, 0);                                    // ...with 8 bytes to spare for the total
    b[8] = static_cast<std::uint8_t>(b[8] + 8);
    ASSERT_NO_THROW(importGltf(writeFile("bin_plus_8.glb", b)));  // consistent: 8 more bytes of BIN
    b.resize(b.size() - 8);
    b[8] = static_cast<std::uint8_t>(b[8] - 8);
    expectInputError(writeFile("bin_over_by_8.glb", b), "BIN chunk 8 bytes past the end");
    b = good;
    b[0] = 'X';
    expectInputError(writeFile("magic.glb", b), "bad magic");

    auto variant = [&](const std::string& name, const std::string& primitive, const std::string& accessors,
                       const std::string& views = R"({"buffer":0,"byteOffset":0,"byteLength":48},
                                                     {"buffer":0,"byteOffset":48,"byteLength":12},
                                                     {"buffer":0,"byteOffset":60,"byteLength":16})",
                       std::vector<std::uint16_t> indices = {0, 1, 2, 0, 2, 3}) {
        expectInputError(writeFile(name + ".glb", glbBytes(squareJson(primitive, accessors, views), squareBin(indices))), name);
    };
    const std::string prim = R"("attributes":{"POSITION":0},"indices":1)";
    variant("accessor_past_view", prim,
            R"({"bufferView":0,"componentType":5126,"count":5,"type":"VEC3"},
               {"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"})");
    variant("accessor_offset_past_view", prim,
            R"({"bufferView":0,"byteOffset":4,"componentType":5126,"count":4,"type":"VEC3"},
               {"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"})");
    variant("huge_count", prim,
            R"({"bufferView":0,"componentType":5126,"count":4611686018427387904,"type":"VEC3"},
               {"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"})");
    variant("view_past_buffer", prim,
            R"({"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"},
               {"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"})",
            R"({"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":1200})");
    variant("stride_too_small", prim,
            R"({"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"},
               {"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"})",
            R"({"buffer":0,"byteOffset":0,"byteLength":48,"byteStride":4},{"buffer":0,"byteOffset":48,"byteLength":12})");
    variant("index_past_vertices", prim,
            R"({"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"},
               {"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"})",
            R"({"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":12})",
            {0, 1, 2, 0, 2, 4});
    variant("float_indices", prim,
            R"({"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"},
               {"bufferView":1,"componentType":5126,"count":3,"type":"SCALAR"})");
    variant("vec2_positions", prim,
            R"({"bufferView":0,"componentType":5126,"count":4,"type":"VEC2"},
               {"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"})");
    variant("bad_component_type", prim,
            R"({"bufferView":0,"componentType":1234,"count":4,"type":"VEC3"},
               {"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"})");
    variant("missing_accessor", R"("attributes":{"POSITION":7},"indices":1)",
            R"({"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"},
               {"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"})");
    variant("missing_view", prim,
            R"({"bufferView":9,"componentType":5126,"count":4,"type":"VEC3"},
               {"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"})");
    variant("attribute_count_mismatch", R"("attributes":{"POSITION":0,"COLOR_0":2},"indices":1)",
            R"({"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"},
               {"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"},
               {"bufferView":2,"componentType":5121,"normalized":true,"count":3,"type":"VEC4"})");

    const std::string text = "{\"asset\":{\"version\":\"2.0\"},\"meshes\":[{";
    expectInputError(writeFile("garbage.gltf", std::vector<std::uint8_t>(text.begin(), text.end())), "truncated JSON");
    expectInputError(writeFile("empty.glb", {}), "empty file");
    expectInputError(test::scratchDir() / "absent.gltf", "missing file");
}

TEST(gltfImport, MutatedFilesNeverCrash) {
    // A deterministic mutation fuzz: random byte, length and index corruptions of a small glb
    // (with colours, an image view and a sparse accessor) must import or throw InputError.
    std::vector<std::uint8_t> bin = squareBin();
    const std::string accessors =
        R"({"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"},
           {"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"},
           {"bufferView":2,"componentType":5121,"normalized":true,"count":4,"type":"VEC4"})";
    std::string json = squareJson(R"("attributes":{"POSITION":0,"COLOR_0":2},"indices":1,"material":0)", accessors);
    json.replace(json.rfind('}'), 1, R"(,"materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],
        "textures":[{"source":0}],"images":[{"bufferView":2,"mimeType":"image/png"}]})");
    const std::vector<std::uint8_t> seed = glbBytes(json, bin);
    ASSERT_NO_THROW(importGltf(writeFile("seed.glb", seed)));
    std::mt19937 rng(1234);
    int accepted = 0, rejected = 0;
    for (int iter = 0; iter < 1500; ++iter) {
        std::vector<std::uint8_t> b = seed;
        const int edits = 1 + static_cast<int>(rng() % 4);
        for (int e = 0; e < edits; ++e) {
            const std::size_t at = rng() % b.size();
            switch (rng() % 4) {
                case 0: b[at] = static_cast<std::uint8_t>(rng()); break;
                case 1: b[at] ^= static_cast<std::uint8_t>(1u << (rng() % 8)); break;
                case 2: b[at] = std::isdigit(b[at]) ? static_cast<std::uint8_t>('0' + rng() % 10) : b[at]; break;
                default: b.resize(at + 1); break;
            }
        }
        try {
            const scene::Scene s = importGltf(writeFile("mutant.glb", b));
            for (const scene::Mesh& m : s.meshes) {
                try {
                    subdivide::refineMesh(m, 0);
                } catch (const InputError&) {
                }
            }
            ++accepted;
        } catch (const InputError&) {
            ++rejected;
        }
    }
    EXPECT_GT(rejected, 0);
    EXPECT_GT(accepted, 0);
}

}  // namespace
}  // namespace heliograph::gltf
