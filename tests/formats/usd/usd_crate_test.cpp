// The crate (usdc) reader against independent references: the text form OpenUSD wrote of the same
// scene (TextureTransformTest.usda beside its .usdc), OpenUSD's documented integer coding example,
// and what OpenUSD makes of its own test files (payloads of crate 0.7, relocates of 0.11, every
// version the shared files carry).
#include <algorithm>

#include "formats/usd/crate.h"
#include "formats/usd/crate_codec.h"
#include "formats/usd/import.h"
#include "formats/usd/inspect.h"
#include "formats/usd/stage.h"
#include "pipeline/core/error.h"
#include "formats/usd/parser.h"
#include "tests/formats/usd/layer_compare.h"
#include "tests/formats/usd/usda_writer.h"
#include "tests/support/test_bytes.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>
#include <lz4.h>

#include <fstream>
#include <set>

using namespace heliograph;
using namespace heliograph::usd;
namespace fs = std::filesystem;

namespace {

fs::path crateDir(const fs::path& assets) { return assets / "usd" / "crate"; }

fs::path textureTransform(const fs::path& assets, const char* ext) {
    return crateDir(assets) / "TextureTransformTest" / (std::string("TextureTransformTest.") + ext);
}

std::shared_ptr<Layer> layerOf(const fs::path& path) {
    AssetResolver resolver;
    return readLayer(path.string(), resolver);
}

template <typename T>
void expectSameVectors(const std::vector<T>& a, const std::vector<T>& b, const std::string& what) {
    ASSERT_EQ(a.size(), b.size()) << what;
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << what << " [" << i << "]";
}

template <typename T>
void expectSamePrimvar(const scene::Primvar<T>& a, const scene::Primvar<T>& b, const std::string& what) {
    expectSameVectors(a.values, b.values, what + " values");
    expectSameVectors(a.indices, b.indices, what + " indices");
    EXPECT_EQ(a.interpolation, b.interpolation) << what;
}

void expectSameTexture(const scene::TextureRef& a, const scene::TextureRef& b, const std::string& what) {
    EXPECT_EQ(a.path, b.path) << what;
    EXPECT_EQ(a.channel, b.channel) << what;
    EXPECT_EQ(a.srgb, b.srgb) << what;
    EXPECT_EQ(a.wrapS, b.wrapS) << what;
    EXPECT_EQ(a.wrapT, b.wrapT) << what;
    EXPECT_EQ(a.transform.offset, b.transform.offset) << what << " UsdTransform2d translation";
    EXPECT_EQ(a.transform.rotation, b.transform.rotation) << what << " UsdTransform2d rotation";
    EXPECT_EQ(a.transform.scale, b.transform.scale) << what << " UsdTransform2d scale";
    EXPECT_EQ(a.scale, b.scale) << what;
    EXPECT_EQ(a.bias, b.bias) << what;
}

}  // namespace

// The two files are one scene (OpenUSD wrote both): every mesh, point, normal, uv, material input
// and UsdTransform2d value the importer reads must come out the same, bit for bit.
TEST(usdCrate, TextureTransformImportsAsItsTextForm) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    scene::Scene text = importUsd(textureTransform(assets, "usda"));
    scene::Scene crate = importUsd(textureTransform(assets, "usdc"));
    ASSERT_EQ(crate.meshes.size(), text.meshes.size());
    ASSERT_GE(text.meshes.size(), 10u);
    for (std::size_t i = 0; i < text.meshes.size(); ++i) {
        const scene::Mesh& a = text.meshes[i];
        const scene::Mesh& b = crate.meshes[i];
        const std::string& n = a.name;
        EXPECT_EQ(a.name, b.name);
        expectSameVectors(a.points, b.points, n + " points");
        expectSameVectors(a.faceVertexCounts, b.faceVertexCounts, n + " faceVertexCounts");
        expectSameVectors(a.faceVertexIndices, b.faceVertexIndices, n + " faceVertexIndices");
        expectSamePrimvar(a.normals, b.normals, n + " normals");
        expectSamePrimvar(a.st, b.st, n + " st");
        expectSamePrimvar(a.displayColor, b.displayColor, n + " displayColor");
        EXPECT_EQ(a.subdivision.scheme, b.subdivision.scheme) << n;
        EXPECT_EQ(a.leftHanded, b.leftHanded) << n;
        EXPECT_EQ(a.doubleSided, b.doubleSided) << n;
        EXPECT_EQ(a.material, b.material) << n;
        EXPECT_EQ(a.subsets.size(), b.subsets.size()) << n;
    }
    ASSERT_EQ(crate.materials.size(), text.materials.size());
    int transformed = 0;
    for (std::size_t i = 0; i < text.materials.size(); ++i) {
        const scene::Material& a = text.materials[i];
        const scene::Material& b = crate.materials[i];
        EXPECT_EQ(a.name, b.name);
        EXPECT_EQ(a.baseColorFactor, b.baseColorFactor) << a.name;
        EXPECT_EQ(a.metallicFactor, b.metallicFactor) << a.name;
        EXPECT_EQ(a.roughnessFactor, b.roughnessFactor) << a.name;
        EXPECT_EQ(a.emissiveFactor, b.emissiveFactor) << a.name;
        EXPECT_EQ(a.ior, b.ior) << a.name;
        EXPECT_EQ(a.alphaMode, b.alphaMode) << a.name;
        EXPECT_EQ(a.alphaCutoff, b.alphaCutoff) << a.name;
        expectSameTexture(a.baseColorTexture, b.baseColorTexture, a.name + " baseColor");
        expectSameTexture(a.metallicTexture, b.metallicTexture, a.name + " metallic");
        expectSameTexture(a.roughnessTexture, b.roughnessTexture, a.name + " roughness");
        expectSameTexture(a.normalTexture, b.normalTexture, a.name + " normal");
        expectSameTexture(a.occlusionTexture, b.occlusionTexture, a.name + " occlusion");
        expectSameTexture(a.emissiveTexture, b.emissiveTexture, a.name + " emissive");
        const auto& t = a.baseColorTexture.transform;
        if (t.rotation != 0.0f || t.offset != glm::vec2(0.0f) || t.scale != glm::vec2(1.0f)) ++transformed;
    }
    EXPECT_GE(transformed, 5) << "the scene is about UsdTransform2d: most materials transform their uvs";
    ASSERT_EQ(crate.instances.size(), text.instances.size());
    for (std::size_t i = 0; i < text.instances.size(); ++i) {
        EXPECT_EQ(text.instances[i].path, crate.instances[i].path);
        EXPECT_EQ(text.instances[i].mesh, crate.instances[i].mesh);
        EXPECT_EQ(text.instances[i].worldTransform, crate.instances[i].worldTransform) << text.instances[i].path;
        EXPECT_EQ(text.instances[i].materialOverride, crate.instances[i].materialOverride);
    }
    const scene::Bounds ba = text.worldBounds(), bb = crate.worldBounds();
    EXPECT_FALSE(ba.empty());
    EXPECT_EQ(ba.min, bb.min);
    EXPECT_EQ(ba.max, bb.max);
    EXPECT_EQ(text.upAxis, crate.upAxis);
    EXPECT_EQ(text.metersPerUnit, crate.metersPerUnit);
    EXPECT_EQ(text.lights.size(), crate.lights.size());
    EXPECT_EQ(text.cameras.size(), crate.cameras.size());
    expectSameVectors(text.warnings, crate.warnings, "warnings");
}

// Below the importer: every spec, child list and field of the two layers, numbers compared at the
// precision each was stored with (the text holds the decimal form of the crate's floats).
TEST(usdCrate, TextureTransformLayersMatchSpecForSpec) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    auto text = layerOf(textureTransform(assets, "usda"));
    auto crate = layerOf(textureTransform(assets, "usdc"));
    std::vector<std::string> differences = test::layerDifferences(*text, *crate);
    for (const auto& d : differences) ADD_FAILURE() << d;
    EXPECT_GT(crate->specs.size(), 200u);
}

// `inspect --json` prints the same document for both, up to the file name.
TEST(usdCrate, TextureTransformInspectJsonMatches) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    auto describe = [&](const char* ext) {
        auto stage = Stage::open(textureTransform(assets, ext).string());
        nlohmann::json j = describeStage(*stage);
        j.erase("file");
        for (auto& prim : j["prims"])  // each prim's stack names its layer: compare by stem
            for (auto& spec : prim["primStack"]) spec["layer"] = fs::path(spec["layer"].get<std::string>()).stem().string();
        return j;
    };
    const nlohmann::json text = describe("usda"), crate = describe("usdc");
    EXPECT_EQ(text, crate) << "text:\n" << text.dump(1) << "\ncrate:\n" << crate.dump(1);
}

namespace {
// OpenUSD's crate test files, shared flattened ("a__b__c.usdc" for a/b/c.usdc), put back in
// their folders so their references to each other resolve. Returns the root of the tree.
fs::path unflattenOpenUsdFiles(const fs::path& flat) {
    const fs::path root = test::scratchDir() / "openusd";
    for (const auto& e : fs::directory_iterator(flat)) {
        const std::string flat = e.path().filename().string();
        std::string rel;
        for (std::size_t i = 0; i < flat.size(); ++i) {
            if (flat.compare(i, 2, "__") == 0) rel += '/', ++i;
            else rel += flat[i];
        }
        fs::create_directories((root / rel).parent_path());
        fs::copy_file(e.path(), root / rel);
    }
    return root;
}

// Layers of OpenUSD's tests that reference files its test folders have but the shared copy does
// not (only crate layers were copied): each is refused naming the missing file, as a missing
// layer is here (OpenUSD warns and composes without it).
const std::map<std::string, std::string>& missingDependencies() {
    static const std::map<std::string, std::string> m = {
        {"usd/bin/usdchecker/testUsdChecker/bad/refAbc.usdc", "alembic.abc"},
        {"usd/bin/usdchecker/testUsdChecker/clean/clean.usdc", "shading.usda"},
        {"usd/usdUtils/testUsdUtilsDependencies/computeAllDependencies/crate.usdc", "sub_a.usd"},
        {"usd/usdUtils/testUsdUtilsDependencyExtractor/crate.usdc", "sub_a.usd"},
        {"usd/usd/testUsdCratePayloadConversionFromVersion07.testenv/crate07SinglePayload.usdc", "Payload.usda"},
    };
    return m;
}
}  // namespace

// Every file under shared/assets/usd/crate reads (all its values decoded, arrays included) and
// imports, or is the one OpenUSD ships as corrupt and is refused with a message naming it.
TEST(usdCrate, EverySharedCrateFileReadsAndImports) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    const fs::path root = crateDir(assets);
    if (!fs::is_directory(root)) GTEST_SKIP() << "no shared/assets/usd/crate";
    std::set<std::string> versions;
    int read = 0;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
        if (!entry.is_regular_file()) continue;
        const fs::path& p = entry.path();
        const std::string bytes = test::readBytes(p);
        if (!isCrate(bytes) && p.extension() != ".usdz") continue;
        const std::string name = p.filename().string();
        if (name == "usd__usd__testUsdReadOutOfBounds__corrupt.usd") {
            try {
                importUsd(p);
                ADD_FAILURE() << name << " was read";
            } catch (const InputError& e) {
                EXPECT_EQ(e.where().file, p.string());
                EXPECT_NE(std::string(e.what()).find("corrupt binary USD (crate) file"), std::string::npos) << e.what();
            }
            continue;
        }
        if (isCrate(bytes)) versions.insert(fmt::format("{}.{}.{}", int(bytes[8]), int(bytes[9]), int(bytes[10])));
        try {
            auto layer = layerOf(p);
            test::resolveAllValues(*layer);
            EXPECT_GT(layer->specs.size(), 1u) << name;
            if (p.parent_path().filename() != "openusd") importUsd(p);
            ++read;
        } catch (const InputError& e) {
            ADD_FAILURE() << name << ": " << e.what();
        }
    }
    EXPECT_GE(read, 41);  // 34 of OpenUSD's, TextureTransformTest, 6 packages
    EXPECT_EQ(versions, (std::set<std::string>{"0.0.1", "0.7.0", "0.8.0", "0.9.0", "0.11.0"}));

    const fs::path tree = unflattenOpenUsdFiles(root / "openusd");
    int imported = 0;
    for (const auto& entry : fs::recursive_directory_iterator(tree)) {
        if (!entry.is_regular_file() || entry.path().filename() == "corrupt.usd") continue;
        const std::string rel = fs::relative(entry.path(), tree).generic_string();
        auto missing = missingDependencies().find(rel);
        try {
            // A missing dependency drops its arc with a warning naming it, as Pcp reports it.
            scene::Scene s = importUsd(entry.path());
            if (missing != missingDependencies().end())
                EXPECT_TRUE(std::any_of(s.warnings.begin(), s.warnings.end(),
                                        [&](const std::string& w) { return w.find(missing->second) != std::string::npos; }))
                    << rel << " imported without a warning naming " << missing->second;
            ++imported;
        } catch (const InputError& e) {
            ADD_FAILURE() << rel << ": " << e.what();
        }
    }
    EXPECT_GE(imported, 25);
}

// A consistency check between the two readers (not a reference): every shared crate layer, written
// out as usda and parsed back, is the same layer. It holds only if the crate reader builds nothing
// the usda parser could not (a value shape, a child list, a field name).
TEST(usdCrate, EverySharedCrateLayerRoundTripsThroughText) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    const fs::path root = crateDir(assets);
    if (!fs::is_directory(root)) GTEST_SKIP() << "no shared/assets/usd/crate";
    int checked = 0;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
        const fs::path& p = entry.path();
        if (!entry.is_regular_file() || p.filename().string().find("corrupt") != std::string::npos) continue;
        if (p.extension() != ".usdz" && !isCrate(test::readBytes(p))) continue;
        auto crate = layerOf(p);
        const test::UsdaText text = test::writeUsda(*crate);
        std::shared_ptr<Layer> back;
        try {
            back = parseUsda(text.text, crate->path);
        } catch (const InputError& e) {
            ADD_FAILURE() << p.filename() << ": the written text does not parse: " << e.what();
            continue;
        }
        std::set<std::string> skipped(text.skipped.begin(), text.skipped.end());
        for (const auto& d : test::layerDifferences(*crate, *back)) {
            bool expected = false;
            for (const auto& s : skipped) {
                const std::string field = s.substr(s.rfind(' ') + 1);
                if (d.find("'" + field + "'") != std::string::npos) expected = true;
            }
            if (!expected) ADD_FAILURE() << p.filename() << ": " << d;
        }
        ++checked;
    }
    EXPECT_GE(checked, 40);
}

// A bootstrap version newer than the reader knows is refused, saying so (OpenUSD refuses a file
// newer than its software the same way).
TEST(usdCrate, NewerVersionsAreRefused) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    const std::string good = test::readBytes(textureTransform(assets, "usdc"));
    for (auto [major, minor] : {std::pair{0, 12}, std::pair{1, 0}, std::pair{0, 255}}) {
        std::string bytes = good;
        bytes[8] = static_cast<char>(major), bytes[9] = static_cast<char>(minor);
        try {
            readCrate(ownBytes(bytes), "new.usdc");
            ADD_FAILURE() << major << "." << minor << " was read";
        } catch (const InputError& e) {
            EXPECT_EQ(e.where().file, "new.usdc");
            EXPECT_NE(std::string(e.what()).find(fmt::format("version {}.{}.0 is newer", major, minor)), std::string::npos)
                << e.what();
        }
    }
    std::string older = good;
    older[9] = 9;  // 0.9.0 reads the same bytes (nothing 0.8 writes changed meaning)
    EXPECT_NO_THROW(readCrate(ownBytes(older), "old.usdc"));
}

// Crate or text by the first bytes, whatever the name says, for files and package members.
TEST(usdCrate, ContentDecidesTheFormatNotTheExtension) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    const fs::path dir = test::scratchDir();
    fs::copy_file(textureTransform(assets, "usdc"), dir / "crate.usda");
    fs::copy_file(textureTransform(assets, "usda"), dir / "text.usdc");
    fs::copy_file(textureTransform(assets, "usdc"), dir / "crate.usd");
    fs::create_directory_symlink(crateDir(assets) / "TextureTransformTest" / "0", dir / "0");
    const std::size_t meshes = importUsd(textureTransform(assets, "usda")).meshes.size();
    for (const char* name : {"crate.usda", "text.usdc", "crate.usd"})
        EXPECT_EQ(importUsd(dir / name).meshes.size(), meshes) << name;
}

// Numeric arrays are decoded when first used: in a freshly read layer they are still LazyValues.
TEST(usdCrate, NumericArraysAreDecodedOnFirstUse) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    auto layer = layerOf(textureTransform(assets, "usdc"));
    const Spec* points = nullptr;
    for (auto& [path, spec] : layer->specs)
        if (path.str().ends_with(".points") && spec.field("default")) points = &spec;
    ASSERT_NE(points, nullptr);
    const Value& v = *points->field("default");
    ASSERT_NE(std::get_if<std::shared_ptr<const LazyValue>>(&v.v), nullptr) << "points should not be decoded yet";
    ASSERT_NE(v.numbers(), nullptr);
    EXPECT_EQ(v.numbers()->width, 3);
    EXPECT_GT(v.numbers()->size(), 0u);
}

// OpenUSD's example of its integer coding (pxr/usd/sdf/integerCoding.cpp): differences
// [123, 1, 1, 100000, 0, 1, 0], most common 1, codes 01 00 00 11 | 01 00 01, then int8(123)
// int32(100000) int8(0) int8(0). LZ4-compressed by liblz4 and framed as one chunk.
TEST(usdCrate, IntegerCodingDecodesTheDocumentedExample) {
    std::string encoded;
    auto put = [&](auto x) { encoded.append(reinterpret_cast<const char*>(&x), sizeof(x)); };
    put(std::int32_t{1});
    put(std::uint8_t{0b11000001});  // codes of elements 0..3, element 0 in the low bits
    put(std::uint8_t{0b00010001});  // elements 4..6
    put(std::int8_t{123});
    put(std::int32_t{100000});
    put(std::int8_t{0});
    put(std::int8_t{0});
    std::uint32_t out[7];
    decodeIntegers(encoded, out, 7, "test");
    const std::uint32_t expected[7] = {123, 124, 125, 100125, 100125, 100126, 100126};
    for (int i = 0; i < 7; ++i) EXPECT_EQ(out[i], expected[i]) << i;

    std::string compressed(1 + LZ4_compressBound(static_cast<int>(encoded.size())), '\0');
    const int n = LZ4_compress_default(encoded.data(), compressed.data() + 1, static_cast<int>(encoded.size()),
                                       static_cast<int>(compressed.size() - 1));
    compressed.resize(1 + n);
    std::string framed;
    const std::uint64_t size = compressed.size();
    framed.append(reinterpret_cast<const char*>(&size), 8);
    framed += compressed;
    CrateCursor at(framed, 0);
    std::vector<std::uint32_t> ints = readCompressedInts32(at, 7, "test");
    for (int i = 0; i < 7; ++i) EXPECT_EQ(ints[i], expected[i]) << i;
    EXPECT_EQ(at.remaining(), 0u);
    // A truncated code section is refused, not read past.
    EXPECT_THROW(decodeIntegers(std::string_view(encoded).substr(0, 8), out, 7, "test"), CrateFormatError);
}

// TfFastCompression's multi-chunk framing: a count byte, then each block after its int32 size.
TEST(usdCrate, Lz4ChunkFramingIsRead) {
    const std::string a(5000, 'a'), b = "then something else";
    std::string framed(1, '\2');
    for (const std::string* part : {&a, &b}) {
        std::string block(LZ4_compressBound(static_cast<int>(part->size())), '\0');
        const std::int32_t n = LZ4_compress_default(part->data(), block.data(), static_cast<int>(part->size()),
                                                    static_cast<int>(block.size()));
        framed.append(reinterpret_cast<const char*>(&n), 4);
        framed.append(block.data(), n);
    }
    EXPECT_EQ(decompressLz4(framed, a.size() + b.size(), "test"), a + b);
    EXPECT_THROW(decompressLz4(framed.substr(0, framed.size() - 3), a.size() + b.size(), "test"), CrateFormatError);
    EXPECT_THROW(decompressLz4(framed, 100, "test"), CrateFormatError);  // more than the caller allows
}

// Crate 0.7 stored a payload as one SdfPayload; OpenUSD reads it as an explicit list op, empty
// when it names no asset (Sdf_CrateDataImpl::_ToPayloadListOpValue).
TEST(usdCrate, Crate07SinglePayloadsBecomeExplicitListOps) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    auto layer = layerOf(crateDir(assets) / "openusd" /
                         "usd__usd__testUsdCratePayloadConversionFromVersion07.testenv__crate07SinglePayload.usdc");
    auto payload = [&](const char* prim) -> const ListOp* {
        const Spec* s = layer->spec(SdfPath(prim));
        const Value* v = s ? s->field("payload") : nullptr;
        return v ? v->listOp() : nullptr;
    };
    const ListOp* one = payload("/PayloadRef1");
    ASSERT_NE(one, nullptr);
    EXPECT_TRUE(one->isExplicit);
    ASSERT_EQ(one->explicitItems.size(), 1u);
    EXPECT_EQ(one->explicitItems[0].get<Reference>()->assetPath, "Payload.usda");
    EXPECT_EQ(one->explicitItems[0].get<Reference>()->primPath, SdfPath("/Parent"));
    const ListOp* none = payload("/PayloadRefNone");
    ASSERT_NE(none, nullptr);
    EXPECT_TRUE(none->isExplicit);
    EXPECT_TRUE(none->explicitItems.empty());
    EXPECT_EQ(payload("/PayloadNoOpinion"), nullptr);
}

// Quaternions are stored imaginary part first; the layer model (like usda) has the real part
// first. AnimatedCube's orientation starts at the identity.
TEST(usdCrate, QuaternionsHaveTheirRealPartFirst) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    auto layer = layerOf(crateDir(assets) / "usdz" / "AnimatedCube.usdz");
    const Spec* orient = nullptr;
    for (auto& [path, spec] : layer->specs)
        if (path.str().ends_with(".xformOp:orient")) orient = &spec;
    ASSERT_NE(orient, nullptr);
    ASSERT_NE(orient->field("timeSamples"), nullptr);
    const TimeSamples* ts = orient->field("timeSamples")->timeSamples();
    ASSERT_NE(ts, nullptr);
    ASSERT_FALSE(ts->samples.empty());
    const NumArray* q = ts->samples.front().value.numbers();
    ASSERT_NE(q, nullptr);
    EXPECT_EQ(q->data, (std::vector<double>{1, 0, 0, 0}));
}

// A usdz whose root layer is crate imports with its textures read from inside the package.
TEST(usdCrate, UsdzCrateRootsReadTheirTexturesFromThePackage) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    const fs::path pkg = crateDir(assets) / "usdz" / "RoughnessTest.usdz";
    scene::Scene s = importUsd(pkg);
    EXPECT_FALSE(s.meshes.empty());
    int packaged = 0;
    for (const auto& m : s.materials)
        for (const scene::TextureRef* t : {&m.baseColorTexture, &m.roughnessTexture, &m.metallicTexture})
            if (t->valid()) {
                EXPECT_EQ(t->path.rfind(pkg.string() + "[", 0), 0u) << t->path;
                EXPECT_FALSE(t->bytes.empty()) << t->path;
                ++packaged;
            }
    EXPECT_GT(packaged, 0);
}
