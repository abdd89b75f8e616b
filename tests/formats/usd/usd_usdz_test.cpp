#include "formats/usd/import.h"
#include "formats/usd/usdz.h"
#include "pipeline/core/error.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>

using namespace heliograph;
using namespace heliograph::usd;

namespace {
// Writes a stored (uncompressed) zip whose member data starts on 64-byte boundaries, padding with
// the local header's extra field as usdzip does. CRCs are left 0: readers of USDZ do not need them.
std::string storedZip(const std::vector<std::pair<std::string, std::string>>& files) {
    std::string out, central;
    auto u16 = [](std::string& s, std::uint32_t v) { s += char(v & 0xff); s += char((v >> 8) & 0xff); };
    auto u32 = [&](std::string& s, std::uint32_t v) { u16(s, v & 0xffff); u16(s, v >> 16); };
    for (auto& [name, data] : files) {
        std::uint32_t offset = static_cast<std::uint32_t>(out.size());
        std::size_t headerEnd = out.size() + 30 + name.size();
        std::uint32_t pad = static_cast<std::uint32_t>((64 - headerEnd % 64) % 64);
        if (pad > 0 && pad < 4) pad += 64;  // an extra field needs at least its 4-byte header
        u32(out, 0x04034b50); u16(out, 20); u16(out, 0); u16(out, 0); u16(out, 0); u16(out, 0);
        u32(out, 0); u32(out, data.size()); u32(out, data.size());
        u16(out, name.size()); u16(out, pad);
        out += name;
        if (pad) { u16(out, 0x1986); u16(out, pad - 4); out += std::string(pad - 4, '\0'); }
        EXPECT_EQ(out.size() % 64, 0u) << name;
        out += data;
        u32(central, 0x02014b50); u16(central, 20); u16(central, 20); u16(central, 0); u16(central, 0);
        u16(central, 0); u16(central, 0); u32(central, 0); u32(central, data.size()); u32(central, data.size());
        u16(central, name.size()); u16(central, 0); u16(central, 0); u16(central, 0); u16(central, 0);
        u32(central, 0); u32(central, offset);
        central += name;
    }
    std::uint32_t cdOffset = static_cast<std::uint32_t>(out.size());
    out += central;
    u32(out, 0x06054b50); u16(out, 0); u16(out, 0); u16(out, files.size()); u16(out, files.size());
    u32(out, central.size()); u32(out, cdOffset); u16(out, 0);
    return out;
}

const char* kRoot = R"(#usda 1.0
(
    defaultPrim = "Root"
)
def Xform "Root"
{
    def Mesh "Tri" (
        prepend apiSchemas = ["MaterialBindingAPI"]
    )
    {
        point3f[] points = [(0, 0, 0), (1, 0, 0), (0, 1, 0)]
        int[] faceVertexCounts = [3]
        int[] faceVertexIndices = [0, 1, 2]
        rel material:binding = </Root/M>
    }
    def "Sub" (
        references = @./sub/part.usda@
    )
    {
    }
    def Material "M"
    {
        token outputs:surface.connect = </Root/M/S.outputs:surface>
        def Shader "S"
        {
            uniform token info:id = "UsdPreviewSurface"
            color3f inputs:diffuseColor.connect = </Root/M/T.outputs:rgb>
            token outputs:surface
        }
        def Shader "T"
        {
            uniform token info:id = "UsdUVTexture"
            asset inputs:file = @./textures/color.png@
            float3 outputs:rgb
        }
    }
}
)";
const char* kPart = R"(#usda 1.0
(
    defaultPrim = "Part"
)
def Xform "Part"
{
    def Cube "Box" {}
}
)";
}  // namespace

TEST(usdUsdz, ReadsAlignedStoredMembers) {
    std::string zip = storedZip({{"root.usda", "hello"}, {"textures/a.png", std::string(100, 'x')}});
    auto pkg = UsdzPackage::fromBytes(zip, "mem.usdz");
    ASSERT_EQ(pkg->members().size(), 2u);
    EXPECT_EQ(pkg->members()[0].name, "root.usda");
    EXPECT_EQ(pkg->members()[0].dataOffset % 64, 0u);
    EXPECT_EQ(pkg->bytes(pkg->members()[0]), "hello");
    ASSERT_TRUE(pkg->find("./textures/a.png"));
    EXPECT_EQ(pkg->bytes(*pkg->find("textures/a.png")).size(), 100u);
    EXPECT_THROW(UsdzPackage::fromBytes("not a zip at all, no records", "bad.usdz"), InputError);
}

TEST(usdUsdz, ImportsRootLayerWithReferencesAndTextures) {
    auto path = test::scratchDir() / "asset.usdz";
    std::string png = "\x89PNG\r\n\x1a\n-fake-";
    std::ofstream(path, std::ios::binary) << storedZip(
        {{"asset.usda", kRoot}, {"sub/part.usda", kPart}, {"textures/color.png", png}});
    scene::Scene s = importUsd(path);
    ASSERT_EQ(s.meshes.size(), 2u);
    ASSERT_EQ(s.materials.size(), 1u);
    const auto& tex = s.materials[0].baseColorTexture;
    EXPECT_EQ(tex.path, path.lexically_normal().string() + "[textures/color.png]");
    EXPECT_EQ(std::string(tex.bytes.begin(), tex.bytes.end()), png);
    EXPECT_EQ(tex.mimeType, "image/png");
    EXPECT_EQ(s.meshes[1].name, "/Root/Sub/Box");
}

// A crate root is read as crate (usd_crate_test reads real ones); this one is only a bootstrap.
TEST(usdUsdz, CorruptCrateRootIsRefused) {
    auto path = test::scratchDir() / "crate.usdz";
    std::ofstream(path, std::ios::binary) << storedZip({{"root.usdc", std::string("PXR-USDC") + std::string(80, '\0')}});
    try {
        importUsd(path);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().file, path.string() + "[root.usdc]");
        EXPECT_NE(std::string(e.what()).find("corrupt binary USD (crate) file"), std::string::npos) << e.what();
    }
    // A crate behind a text extension is detected by its magic too.
    std::ofstream(path, std::ios::binary) << storedZip({{"root.usd", std::string("PXR-USDC") + std::string(80, '\0')}});
    EXPECT_THROW(importUsd(path), InputError);
}
