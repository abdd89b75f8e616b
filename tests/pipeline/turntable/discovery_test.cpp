// Discovery over binary inputs: crate layers (whatever their extension) name what they compose,
// so a crate layer referenced by another is no scene of its own and is in the referencing scene's
// closure; a standalone .usdc, a .usdz (with a crate root) and a .glb are scenes, and what a
// package or a .glb names outside itself is in their closure.
#include "pipeline/turntable/discovery.h"
#include "tests/support/test_bytes.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>

#include <cstring>

namespace heliograph::turntable {
namespace {
namespace fs = std::filesystem;

std::vector<std::string> stems(const Discovery& d) {
    std::vector<std::string> out;
    for (const auto& s : d.scenes) out.push_back(s.stem);
    return out;
}

const DiscoveredScene* scene(const Discovery& d, const std::string& stem) {
    for (const auto& s : d.scenes)
        if (s.stem == stem) return &s;
    return nullptr;
}

std::vector<std::string> layers(const DiscoveredScene& s) {
    std::vector<std::string> out;
    for (const auto& l : s.layers) out.push_back(l.first);
    return out;
}

// A binary glTF whose JSON chunk names an external buffer.
std::string glbNaming(const std::string& uri) {
    std::string j = R"({"asset":{"version":"2.0"},"buffers":[{"uri":")" + uri + R"(","byteLength":4}]})";
    while (j.size() % 4) j += ' ';
    auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
    return "glTF" + u32(2) + u32(static_cast<std::uint32_t>(12 + 8 + j.size())) + u32(static_cast<std::uint32_t>(j.size())) +
           "JSON" + j;
}

TEST(Discovery, CrateLayersPackagesAndGlbFiles) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    const fs::path crate = assets / "usd" / "crate";
    const fs::path d = test::scratchDir();
    // A crate root that references a crate model (OpenUSD's relocates test), under .usdc names.
    fs::create_directories(d / "reloc");
    fs::copy_file(crate / "openusd" / "usd__usd__testUsdCrateRelocates.testenv__root_no_relocates.usdc", d / "reloc" / "root.usdc");
    fs::copy_file(crate / "openusd" / "usd__usd__testUsdCrateRelocates.testenv__model.usdc", d / "reloc" / "model.usdc");
    // A text layer referencing a crate layer named .usd.
    test::writeBytes(d / "shot.usda", "#usda 1.0\ndef \"A\" (references = @geo/mesh.usd@) {}\n");
    fs::create_directories(d / "geo");
    fs::copy_file(crate / "TextureTransformTest" / "TextureTransformTest.usdc", d / "geo" / "mesh.usd");
    // A package with a crate root, and a .glb with an external buffer.
    fs::copy_file(crate / "usdz" / "RoughnessTest.usdz", d / "rough.usdz");
    test::writeBytes(d / "model.glb", glbNaming("model.bin"));
    test::writeBytes(d / "model.bin", "abcd");

    engine::FileIndex index("");
    Discovery found = discoverScenes(d, index);
    EXPECT_EQ(stems(found), (std::vector<std::string>{"model", "root", "rough", "shot"}));
    ASSERT_TRUE(scene(found, "root") && scene(found, "shot") && scene(found, "model"));
    EXPECT_EQ(layers(*scene(found, "root")), (std::vector<std::string>{"model.usdc", "root.usdc"}));
    EXPECT_EQ(layers(*scene(found, "shot")), (std::vector<std::string>{"geo/mesh.usd", "shot.usda"}));
    EXPECT_EQ(layers(*scene(found, "model")), (std::vector<std::string>{"model.bin", "model.glb"}));
    EXPECT_EQ(layers(*scene(found, "rough")), (std::vector<std::string>{"rough.usdz"}));
    ASSERT_EQ(found.others.size(), 2u) << "mesh.usd and model.usdc are referenced";
}

// A package's layers that name files outside it make those files part of its closure (and not
// scenes); names inside the package are its own.
TEST(Discovery, PackagesNameWhatLiesOutsideThem) {
    const fs::path d = test::scratchDir();
    // A stored zip of one text member (the same layout usdzArchive writes; 64-byte alignment is
    // not needed to be read).
    const std::string root = "#usda 1.0\n(\n subLayers = [@../lights.usda@, @inner.usda@]\n)\n";
    auto u16 = [](std::uint16_t v) { return std::string(reinterpret_cast<const char*>(&v), 2); };
    auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
    const std::string name = "root.usda";
    std::string zip = u32(0x04034b50) + u16(20) + u16(0) + u16(0) + u16(0) + u16(0) + u32(0) +
                      u32(static_cast<std::uint32_t>(root.size())) + u32(static_cast<std::uint32_t>(root.size())) +
                      u16(static_cast<std::uint16_t>(name.size())) + u16(0) + name + root;
    const std::uint32_t cd = static_cast<std::uint32_t>(zip.size());
    std::string central = u32(0x02014b50) + u16(20) + u16(20) + u16(0) + u16(0) + u16(0) + u16(0) + u32(0) +
                          u32(static_cast<std::uint32_t>(root.size())) + u32(static_cast<std::uint32_t>(root.size())) +
                          u16(static_cast<std::uint16_t>(name.size())) + u16(0) + u16(0) + u16(0) + u16(0) + u32(0) +
                          u32(0) + name;
    zip += central + u32(0x06054b50) + u16(0) + u16(0) + u16(1) + u16(1) + u32(static_cast<std::uint32_t>(central.size())) +
           u32(cd) + u16(0);
    fs::create_directories(d / "pkg");
    test::writeBytes(d / "pkg" / "p.usdz", zip);
    test::writeBytes(d / "lights.usda", "#usda 1.0\n");
    engine::FileIndex index("");
    Discovery found = discoverScenes(d, index);
    EXPECT_EQ(stems(found), (std::vector<std::string>{"p"})) << "lights.usda is the package's sublayer";
    ASSERT_EQ(found.scenes.size(), 1u);
    EXPECT_EQ(layers(found.scenes[0]), (std::vector<std::string>{"../lights.usda", "p.usdz"}));
}

}  // namespace
}  // namespace heliograph::turntable
