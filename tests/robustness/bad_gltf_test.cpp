// `heliograph inspect` on glTF files it must refuse: glb containers with bad magic, versions and
// chunk lengths, accessors and buffer views out of range, indices past the vertex buffer, NaN
// positions, broken JSON and missing buffers. One stderr line naming the file, exit 2, nothing on
// stdout, before the deadline.
#include "tests/robustness/bad_files.h"
#include "tests/robustness/refusal.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace heliograph::robustness {
namespace {

namespace fs = std::filesystem;

struct BadGltf {
    std::string name;
    std::string file;   // "scene.glb" or "scene.gltf"
    std::string bytes;
};

void PrintTo(const BadGltf& b, std::ostream* os) { *os << b.name; }

const std::vector<float> kTri = {0, 0, 0, 1, 0, 0, 0, 1, 0};

// Replaces the first occurrence of `from` in the JSON chunk of `g` (keeps lengths honest).
Glb edited(Glb g, const std::string& from, const std::string& to) {
    auto at = g.json.find(from);
    if (at == std::string::npos) ADD_FAILURE() << "no '" << from << "' in " << g.json;
    else g.json.replace(at, from.size(), to);
    return g;
}

std::vector<BadGltf> badGltfs() {
    std::vector<BadGltf> v;
    auto glb = [&](std::string name, const Glb& g) { v.push_back({std::move(name), "scene.glb", g.bytes()}); };
    auto raw = [&](std::string name, std::string bytes, std::string file = "scene.glb") {
        v.push_back({std::move(name), std::move(file), std::move(bytes)});
    };
    const Glb good = triangleGlb(kTri, {0, 1, 2});
    const std::string goodBytes = good.bytes();
    // --- the container
    raw("Empty", "");
    raw("ElevenBytes", goodBytes.substr(0, 11));
    raw("HeaderOnly", goodBytes.substr(0, 12));
    raw("TruncatedInJson", goodBytes.substr(0, 40));
    raw("TruncatedInBin", goodBytes.substr(0, goodBytes.size() - 10));
    raw("Garbage", garbage(2048, 21));
    { Glb g = good; g.magic = 0x12345678; glb("BadMagic", g); }
    { Glb g = good; g.version = 1; glb("Version1", g); }
    { Glb g = good; g.version = 3; glb("Version3", g); }
    { Glb g = good; g.totalLength = 1ll << 31; glb("TotalLengthPastFile", g); }
    { Glb g = good; g.totalLength = 16; glb("TotalLengthTooSmall", g); }
    { Glb g = good; g.jsonLength = 0xfffffff0ll; glb("JsonChunkLengthHuge", g); }
    { Glb g = good; g.jsonLength = 0; glb("JsonChunkLengthZero", g); }
    {
        Glb g = good;
        g.jsonLength = static_cast<long long>((good.json.size() + 3) / 4 * 4) + 2;  // runs into the BIN header
        glb("JsonChunkLengthMisaligned", g);
    }
    { Glb g = good; g.binLength = 0x7ffffff0ll; glb("BinChunkLengthHuge", g); }
    { Glb g = good; g.binLength = static_cast<long long>(good.bin.size()) + 8; glb("BinChunkLengthEightPastEnd", g); }
    { Glb g = good; g.jsonType = 0x4E4942; glb("FirstChunkNotJson", g); }
    { Glb g = good; g.binType = 0x58585858; glb("SecondChunkUnknownType", g); }
    { Glb g = good; g.bin.clear(); glb("NoBinChunk", g); }
    { Glb g = good; g.json = "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [ {"; glb("JsonTruncated", g); }
    { Glb g = good; g.json = std::string("{\"asset\"\0: 1}", 13); glb("JsonNulByte", g); }
    { Glb g = good; g.json = "[1, 2, 3]"; glb("JsonNotAnObject", g); }
    { Glb g = good; g.json = "{\"meshes\": []}"; glb("NoAssetVersion", g); }
    // --- buffers, views, accessors out of range
    glb("BufferLongerThanBin", edited(good, "\"buffers\":[{\"byteLength\":", "\"buffers\":[{\"byteLength\":99999"));
    glb("ViewPastBuffer", edited(good, "\"byteOffset\":0,", "\"byteOffset\":1000000,"));
    glb("ViewLengthHuge", edited(good, "\"byteOffset\":0,\"byteLength\":", "\"byteOffset\":0,\"byteLength\":4000000000"));
    glb("ViewOfMissingBuffer", edited(good, "{\"buffer\":0,", "{\"buffer\":7,"));
    glb("AccessorCountPastView", triangleGlb(kTri, {0, 1, 2}, 1000));
    glb("AccessorCountHuge", triangleGlb(kTri, {0, 1, 2}, 2000000000));
    glb("AccessorOffsetPastView", edited(good, "\"componentType\":5126,", "\"componentType\":5126,\"byteOffset\":400,"));
    glb("AccessorOfMissingView", edited(good, "{\"bufferView\":0,", "{\"bufferView\":9,"));
    glb("AccessorBadComponentType", edited(good, "\"componentType\":5126,", "\"componentType\":1234,"));
    glb("PositionNotVec3", edited(good, "\"type\":\"VEC3\"", "\"type\":\"MAT4\""));
    glb("StrideSmallerThanElement", edited(good, "\"byteOffset\":0,", "\"byteOffset\":0,\"byteStride\":4,"));
    glb("PrimitiveMissingAccessor", edited(good, "\"POSITION\":0", "\"POSITION\":42"));
    glb("IndicesMissingAccessor", edited(good, "\"indices\":1", "\"indices\":42"));
    glb("MeshOfMissingNode", edited(good, "\"nodes\":[{\"mesh\":0}]", "\"nodes\":[{\"mesh\":5}]"));
    glb("SceneOfMissingNode", edited(good, "\"scenes\":[{\"nodes\":[0]}]", "\"scenes\":[{\"nodes\":[3]}]"));
    glb("SparseIndicesOutOfRange",
        edited(good, "\"type\":\"VEC3\",\"count\":3,",
               "\"type\":\"VEC3\",\"count\":3,\"sparse\":{\"count\":4,\"indices\":{\"bufferView\":1,\"componentType\":5123},"
               "\"values\":{\"bufferView\":0}},"));
    // --- indices past the vertex buffer, NaN positions
    glb("IndexPastVertices", triangleGlb(kTri, {0, 1, 3}));
    glb("IndexFarPastVertices", triangleGlb(kTri, {0, 1, 65535}));
    glb("NaNPosition", triangleGlb({0, 0, 0, 1, 0, 0, NAN, 1, 0}, {0, 1, 2}));
    glb("InfPosition", triangleGlb({0, 0, 0, INFINITY, 0, 0, 0, 1, 0}, {0, 1, 2}));
    // --- .gltf text
    raw("GltfNotJson", "this is not json", "scene.gltf");
    raw("GltfMissingBuffer",
        R"({"asset":{"version":"2.0"},"buffers":[{"uri":"nowhere.bin","byteLength":36}],)"
        R"("bufferViews":[{"buffer":0,"byteLength":36}],"accessors":[{"bufferView":0,"componentType":5126,"type":"VEC3","count":3}],)"
        R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]})",
        "scene.gltf");
    raw("GltfBadDataUri",
        R"({"asset":{"version":"2.0"},"buffers":[{"uri":"data:application/octet-stream;base64,@@@@","byteLength":36}],)"
        R"("bufferViews":[{"buffer":0,"byteLength":36}],"accessors":[{"bufferView":0,"componentType":5126,"type":"VEC3","count":3}],)"
        R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]})",
        "scene.gltf");
    raw("GltfShortDataUri",
        R"({"asset":{"version":"2.0"},"buffers":[{"uri":"data:application/octet-stream;base64,AAAA","byteLength":36}],)"
        R"("bufferViews":[{"buffer":0,"byteLength":36}],"accessors":[{"bufferView":0,"componentType":5126,"type":"VEC3","count":3}],)"
        R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]})",
        "scene.gltf");
    raw("GltfDeepJson", std::string(100000, '[') + std::string(100000, ']'), "scene.gltf");
    return v;
}

// Malformed in ways tinygltf reads leniently (a negative byteOffset parses as absent): these may
// import or be refused, but must never crash, hang or read out of range.
std::vector<BadGltf> lenientGltfs() {
    const Glb good = triangleGlb(kTri, {0, 1, 2});
    return {{"ViewNegativeOffset", "scene.glb", edited(good, "\"byteOffset\":0,", "\"byteOffset\":-64,").bytes()},
            {"AccessorNegativeCount", "scene.glb", edited(good, "\"type\":\"SCALAR\",\"count\":3", "\"type\":\"SCALAR\",\"count\":-3").bytes()},
            {"NullEverywhere", "scene.glb", edited(good, "\"scene\":0,", "\"scene\":null,\"extensionsUsed\":null,").bytes()}};
}

class LenientGltfTest : public ::testing::TestWithParam<BadGltf> {};

TEST_P(LenientGltfTest, InspectImportsOrRefusesCleanly) {
    const BadGltf& b = GetParam();
    const fs::path dir = test::scratchDir();
    writeBytes(dir / b.file, b.bytes);
    RunResult r = runHeliograph({"inspect", (dir / b.file).string()});
    if (r.status == 0) EXPECT_EQ(r.err, "") << describe(r);
    else expectRefusal(r, dir / b.file);
}

INSTANTIATE_TEST_SUITE_P(Robustness, LenientGltfTest, ::testing::ValuesIn(lenientGltfs()),
                         [](const auto& info) { return info.param.name; });

class BadGltfTest : public ::testing::TestWithParam<BadGltf> {};

TEST_P(BadGltfTest, InspectRefusesWithOneLine) {
    const BadGltf& b = GetParam();
    const fs::path dir = test::scratchDir();
    writeBytes(dir / b.file, b.bytes);
    expectInspectRefuses(dir / b.file);
    expectInspectRefuses(dir / b.file, Location::Optional, {"--json"});
}

INSTANTIATE_TEST_SUITE_P(Robustness, BadGltfTest, ::testing::ValuesIn(badGltfs()),
                         [](const auto& info) { return info.param.name; });

// The honest file the cases above corrupt imports.
TEST(BadGltf, TheUncorruptedTriangleImports) {
    const fs::path dir = test::scratchDir();
    writeBytes(dir / "scene.glb", triangleGlb(kTri, {0, 1, 2}).bytes());
    RunResult r = runHeliograph({"inspect", (dir / "scene.glb").string()});
    EXPECT_EQ(r.status, 0) << describe(r);
}

// A zero-area face is legal: it imports, and nothing in the report is NaN.
TEST(BadGltf, ZeroAreaFacesImport) {
    const fs::path dir = test::scratchDir();
    writeBytes(dir / "scene.glb", triangleGlb({0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1}, {0, 1, 2, 0, 0, 3}).bytes());
    RunResult r = runHeliograph({"inspect", "--json", (dir / "scene.glb").string()});
    EXPECT_EQ(r.status, 0) << describe(r);
    EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
}

TEST(BadUsdMesh, ZeroAreaFacesImport) {
    const fs::path dir = test::scratchDir();
    writeBytes(dir / "scene.usda",
               usda("def Mesh \"M\" {\n    point3f[] points = [(0,0,0), (0,0,0), (0,0,0), (1,1,1)]\n"
                    "    int[] faceVertexCounts = [3, 3, 4]\n    int[] faceVertexIndices = [0, 1, 2, 0, 0, 0, 0, 1, 2, 3]\n}\n"));
    for (const char* level : {"low", "medium"}) {
        RunResult r = runHeliograph({"inspect", "--json", "--complexity", level, (dir / "scene.usda").string()});
        EXPECT_EQ(r.status, 0) << describe(r);
        EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
    }
}

}  // namespace
}  // namespace heliograph::robustness
