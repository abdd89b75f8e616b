// Writes small, valid seed inputs for the fuzzers that tests/data and shared/assets do not cover
// well: KTX2 textures (2D and cube, several formats and mip chains), USDZ packages, tiny .hdr and
// .exr lat-longs, a glb triangle, and usda layers that touch every arc and schema import reads.
// Usage: fuzz_make_seeds DIR  (creates DIR/<target>/...)
#include "formats/ktx2/ktx2_writer.h"
#include "formats/ktx2/vk_format.h"
#include "tests/robustness/bad_files.h"

#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;
using namespace heliograph;

namespace {

ktx2::Texture texture(std::uint32_t format, std::uint32_t size, std::uint32_t faces, std::uint32_t levels) {
    ktx2::Texture t;
    t.vkFormat = format;
    t.width = t.height = size;
    t.faceCount = faces;
    t.levelCount = levels;
    for (std::uint32_t i = 0; i < levels; ++i) {
        std::vector<std::uint8_t> bytes(ktx2::levelByteSize(format, size, size, faces, i));
        for (std::size_t b = 0; b < bytes.size(); ++b) bytes[b] = static_cast<std::uint8_t>(b * 7 + i);
        t.levels.push_back(std::move(bytes));
    }
    t.keyValues["heliograph.seed"] = "1";
    return t;
}

void put(const fs::path& path, const std::string& bytes) {
    fs::create_directories(path.parent_path());
    robustness::writeBytes(path, bytes);
}

const char* kUsdaSeeds[] = {
    R"(#usda 1.0
(
    defaultPrim = "World"
    upAxis = "Z"
    metersPerUnit = 1
    subLayers = [@other.usda@]
)
def Xform "World" (
    kind = "component"
    variantSets = "look"
    variants = { string look = "red" }
) {
    double3 xformOp:translate = (1, 2, 3)
    float xformOp:rotateY.timeSamples = { 0: 0, 10: 90 }
    uniform token[] xformOpOrder = ["xformOp:translate", "xformOp:rotateY"]
    variantSet "look" = {
        "red" { color3f[] primvars:displayColor = [(1, 0, 0)] }
        "blue" { color3f[] primvars:displayColor = [(0, 0, 1)] }
    }
    def "Ref" (references = @other.usda@</A>) { }
    def "Pay" (payload = @other.usda@) { }
    def "Inh" (inherits = </C>) { }
    def Sphere "S" { double radius = 2 }
    def Cube "K" { double size = 1 }
    def Cylinder "Y" { }
    def Capsule "P" { }
    def Cone "N" { }
}
)",
    R"(#usda 1.0
def Mesh "M" (
    prepend apiSchemas = ["MaterialBindingAPI"]
) {
    point3f[] points = [(0,0,0), (1,0,0), (1,1,0), (0,1,0), (0.5,0.5,1)]
    int[] faceVertexCounts = [4, 3, 3, 3, 3]
    int[] faceVertexIndices = [0, 1, 2, 3, 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4]
    normal3f[] normals = [(0,0,1), (0,0,1), (0,0,1), (0,0,1), (0,0,1)] (interpolation = "vertex")
    texCoord2f[] primvars:st = [(0,0), (1,0), (1,1), (0,1)] (interpolation = "faceVarying")
    int[] primvars:st:indices = [0, 1, 2, 3, 0, 1, 2, 1, 2, 3, 2, 3, 0, 3, 0, 1]
    int[] creaseIndices = [0, 1, 2]
    int[] creaseLengths = [3]
    float[] creaseSharpnesses = [2]
    int[] cornerIndices = [3]
    float[] cornerSharpnesses = [5]
    int[] holeIndices = [4]
    uniform token subdivisionScheme = "catmullClark"
    uniform token interpolateBoundary = "edgeAndCorner"
    uniform token faceVaryingLinearInterpolation = "cornersPlus1"
    rel material:binding = </Mat>
    def GeomSubset "Top" {
        uniform token elementType = "face"
        uniform token familyName = "materialBind"
        int[] indices = [1, 2]
        rel material:binding = </Mat>
    }
}
def Material "Mat" {
    token outputs:surface.connect = </Mat/PBR.outputs:surface>
    def Shader "PBR" {
        uniform token info:id = "UsdPreviewSurface"
        color3f inputs:diffuseColor.connect = </Mat/Tex.outputs:rgb>
        float inputs:metallic = 0.5
        float inputs:roughness = 0.25
        normal3f inputs:normal.connect = </Mat/Tex.outputs:rgb>
        token outputs:surface
    }
    def Shader "Tex" {
        uniform token info:id = "UsdUVTexture"
        asset inputs:file = @tex.png@
        token inputs:wrapS = "repeat"
        float4 inputs:scale = (1, 1, 1, 1)
        float2 inputs:st.connect = </Mat/Reader.outputs:result>
        float3 outputs:rgb
    }
    def Shader "Reader" {
        uniform token info:id = "UsdPrimvarReader_float2"
        string inputs:varname = "st"
        float2 outputs:result
    }
}
def DomeLight "Sky" {
    asset inputs:texture:file = @sky.hdr@
    float inputs:intensity = 2
    float inputs:exposure = 1
}
def DistantLight "Sun" { float inputs:angle = 1 }
def Camera "Cam" { float focalLength = 35 float verticalAperture = 20 }
)",
};

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
        return 2;
    }
    const fs::path dir = argv[1];
    using namespace ktx2::format;
    int n = 0;
    for (auto [format, size, faces, levels] : {std::tuple{R16G16B16A16_SFLOAT, 8u, 1u, 4u}, {R32G32B32A32_SFLOAT, 4u, 6u, 3u},
                                               {R8G8B8A8_UNORM, 4u, 1u, 1u}, {R16G16_SFLOAT, 8u, 1u, 1u},
                                               {R32_SFLOAT, 2u, 6u, 2u}, {R8G8B8A8_SRGB, 16u, 1u, 5u}}) {
        auto bytes = ktx2::encode(texture(format, size, faces, levels));
        put(dir / "ktx2" / ("seed" + std::to_string(n++) + ".ktx2"), std::string(bytes.begin(), bytes.end()));
    }
    using namespace robustness;
    put(dir / "usdz" / "seed0.usdz", usdzArchive({{"root.usda", kUsdaSeeds[1]}, {"tex.png", "\x89PNG\r\n\x1a\n"}}));
    put(dir / "usdz" / "seed1.usdz",
        usdzArchive({{"root.usda", "#usda 1.0\ndef \"A\" (references = @inner/b.usda@</B>) {\n}\n"},
                     {"inner/b.usda", "#usda 1.0\ndef Sphere \"B\" {\n}\n"}}));
    put(dir / "latlong" / "seed0.hdr", hdrImage(16, 8));
    put(dir / "latlong" / "seed1.hdr", hdrImage(64, 32));  // run-length encodable width
    writeExrImage(dir / "latlong" / "seed2.exr", 16, 8);
    put(dir / "gltf" / "seed0.glb", triangleGlb({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, {0, 1, 2, 2, 1, 3}).bytes());
    int u = 0;
    for (const char* text : kUsdaSeeds) put(dir / "usda" / ("seed" + std::to_string(u++) + ".usda"), text);
    return 0;
}
