// `heliograph inspect` on USD scenes it must refuse: every kind of syntax error, unterminated
// strings and blocks, wrong value types, huge arrays, 100000-deep nesting, crate files where text
// is expected, corrupt packages, bad mesh topology. Each is one stderr line naming the file (with
// line:column where the text has one), exit status 2, nothing on stdout, finished before the
// harness deadline. Composition errors Pcp recovers from (cycles, missing layers) compose with a
// located warning instead.
#include <gtest/gtest.h>

#include <cctype>
#include <functional>
#include <map>

#include "tests/robustness/bad_files.h"
#include "tests/robustness/refusal.h"
#include "tests/support/test_paths.h"

namespace heliograph::robustness {
namespace {

namespace fs = std::filesystem;

struct BadScene {
    std::string name;
    std::map<std::string, std::string> files;  // written into the scratch dir; "scene.usda" is opened
    Location location = Location::Required;
    std::string named = "scene.usda";  // the file the error must start with
    std::string needle;                // a phrase the message must contain (optional)
    std::string root = "scene.usda";
};

std::string repeat(const std::string& s, int n) {
    std::string out;
    out.reserve(s.size() * static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) out += s;
    return out;
}

const std::string kTriangle = "[(0,0,0), (1,0,0), (0,1,0)]";

std::vector<BadScene> badScenes() {
    std::vector<BadScene> v;
    auto add = [&](std::string name, std::string text, std::string needle = "", Location loc = Location::Required) {
        BadScene b;
        b.name = std::move(name);
        b.files["scene.usda"] = std::move(text);
        b.needle = std::move(needle);
        b.location = loc;
        v.push_back(std::move(b));
    };
    // --- the header
    add("EmptyFile", "", "", Location::Optional);
    add("NoHeader", "def \"A\" {\n}\n", "#usda 1.0");
    add("BinaryJunk", "#usda 1.0\n" + garbage(512, 3));
    add("NulBytes", std::string("#usda 1.0\ndef \"A\" {\n  float x = 1\0\0\0\n}\n", 34));
    // --- syntax errors, one of each kind
    add("StrayCloseBrace", usda("def \"A\" {\n}\n}\n"));
    add("MissingPrimName", usda("def {\n}\n"));
    add("BadSpecifier", usda("deff \"A\" {\n}\n"));
    add("MissingOpenBrace", usda("def \"A\"\n float x = 1\n}\n"));
    add("AttributeWithoutType", usda("def \"A\" {\n    x = 1\n}\n"));
    add("MissingValue", usda("def \"A\" {\n    float x =\n}\n"));
    add("BadNumber", usda("def \"A\" {\n    float x = 1.2.3e\n}\n"));
    add("BadPathInReference", usda("def \"A\" (references = @x.usda@<not a path>) {\n}\n"));
    add("BadMetadataKey", usda("def \"A\" (\n    = 3\n) {\n}\n"));
    add("BadListOp", usda("def \"A\" (\n    sideways references = @x.usda@\n) {\n}\n"));
    add("BadTimeSamples", usda("def \"A\" {\n    float x.timeSamples = { 0: 1, 1 }\n}\n"));
    add("BadDictionary", usda("def \"A\" (\n    customData = { int a = }\n) {\n}\n"));
    add("BadVariantSet", usda("def \"A\" (\n    variantSets = \"v\"\n) {\n    variantSet \"v\" = {\n        \"a\" { "
                              "}\n        b\n    }\n}\n"));
    add("BadConnection", usda("def \"A\" {\n    float x.connect = 3\n}\n"));
    add("ControlCharacter", usda("def \"A\" {\n    float \x01x = 1\n}\n"));
    // --- unterminated things
    add("UnterminatedString", usda("def \"A\" {\n    string s = \"abc\n}\n"), "unterminated");
    add("UnterminatedTripleString", usda("def \"A\" {\n    string s = \"\"\"abc\n}\n"), "unterminated");
    add("UnterminatedAssetPath", usda("def \"A\" {\n    asset a = @foo.png\n}\n"));
    add("UnterminatedPath", usda("def \"A\" {\n    rel r = </A\n}\n"));
    add("UnterminatedPrim", usda("def \"A\" {\n    def \"B\" {\n"), "unterminated");
    add("UnterminatedMetadata", usda("def \"A\" (\n    kind = \"component\"\n"));
    add("UnterminatedLayerMetadata", "#usda 1.0\n(\n    upAxis = \"Y\"\n");
    add("UnterminatedArray", usda("def \"A\" {\n    float[] x = [1, 2\n}\n"));
    add("UnterminatedTuple", usda("def \"A\" {\n    float3 x = (1, 2\n}\n"));
    add("UnterminatedDictionary", usda("def \"A\" (\n    customData = { int a = 1\n) {\n}\n"));
    add("UnterminatedVariantSet", usda("def \"A\" {\n    variantSet \"v\" = {\n        \"a\" {\n"));
    add("UnterminatedComment", usda("def \"A\" {\n    /* never closed\n}\n"), "", Location::Optional);
    // --- wrong value types
    add("StringForPoints", usda("def Mesh \"M\" {\n    point3f[] points = \"hello\"\n}\n"), "wrong value type");
    add("FloatForIntArray", usdaMesh(kTriangle, "[1.5]", "[0, 1, 2]"));
    add("ScalarsForPoints", usda("def Mesh \"M\" {\n    point3f[] points = [1, 2, 3]\n}\n"));
    add("TupleArity", usda("def \"A\" {\n    float3 x = (1, 2)\n}\n"));
    add("ArrayForScalar", usda("def \"A\" {\n    float x = [1, 2]\n}\n"));
    add("StringForBool", usda("def \"A\" {\n    bool b = \"yes\"\n}\n"));
    add("NumberForAsset", usda("def \"A\" {\n    asset a = 3\n}\n"));
    add("PathForToken", usda("def \"A\" {\n    token t = </A>\n}\n"));
    add("MatrixWrongShape", usda("def Xform \"X\" {\n    matrix4d xformOp:transform = ((1,0,0),(0,1,0),(0,0,1))\n    "
                                 "uniform token[] xformOpOrder = [\"xformOp:transform\"]\n}\n"));
    add("ReferenceNotAnAsset", usda("def \"A\" (references = 3) {\n}\n"));
    add("SubLayersNotAssets", "#usda 1.0\n(\n    subLayers = [\"a.usda\"]\n)\n");
    // --- what OpenUSD refuses: unregistered type names, unreadable versions, integers that do
    // not fit their type
    add("UnknownTypeName", usda("def \"A\" {\n    flaot x = 1\n}\n"), "unknown value type 'flaot'");
    add("UnknownArrayTypeName", usda("def Mesh \"M\" {\n    pont3f[] points = [(0,0,0)]\n}\n"), "unknown value type");
    add("UnknownTypeInDictionary", usda("def \"A\" (\n    customData = { strnig s = \"a\" }\n) {\n}\n"),
        "unknown value type 'strnig'");
    add("DictionaryAsAttributeType", usda("def \"A\" {\n    dictionary d = {}\n}\n"), "unknown value type");
    add("ArrayOfOpaque", usda("def \"A\" {\n    opaque[] o\n}\n"), "unknown value type 'opaque[]'");
    add("UnsupportedVersion", "#usda 9.9\ndef \"A\" {\n}\n", "unsupported usda version '9.9'");
    add("UnsupportedMajorVersion", "#usda 2.0\ndef \"A\" {\n}\n", "unsupported usda version");
    add("UnsupportedMinorVersion", "#usda 1.2\ndef \"A\" {\n}\n", "unsupported usda version");
    add("MalformedVersion", "#usda one\ndef \"A\" {\n}\n", "malformed usda version");
    add("MissingVersion", "#usda\ndef \"A\" {\n}\n", "missing usda version");
    add("IntOverflow", usda("def \"A\" {\n    int x = 99999999999999999999\n}\n"), "out of range");
    add("IntJustPastRange", usda("def \"A\" {\n    int x = 2147483648\n}\n"), "out of range");
    add("UcharOverflow", usda("def \"A\" {\n    uchar c = 256\n}\n"), "out of range");
    add("NegativeUint", usda("def \"A\" {\n    uint u = -1\n}\n"), "out of range");
    add("Int64Overflow", usda("def \"A\" {\n    int64 i = 9223372036854775808\n}\n"), "out of range");
    add("Uint64Overflow", usda("def \"A\" {\n    uint64 i = 18446744073709551616\n}\n"), "out of range");
    add("IndexOverflowsInt", usdaMesh(kTriangle, "[3]", "[0, 1, 4294967298]"), "out of range");
    add("Int3Overflow", usda("def \"A\" {\n    int3 v = (1, 2, 99999999999)\n}\n"), "out of range");
    add("IntOverflowInTimeSamples", usda("def \"A\" {\n    int x.timeSamples = { 0: 1, 1: 3000000000 }\n}\n"),
        "out of range");
    add("IntOverflowInDictionary", usda("def \"A\" (\n    customData = { int n = 3000000000 }\n) {\n}\n"),
        "out of range");
    add("FloatForInt", usda("def \"A\" {\n    int x = 1.5\n}\n"), "expected an integer");
    // --- huge arrays: the parser must get through them and still point at the line and column
    {
        std::string big = "[" + repeat("0, ", 2000000) + "0";
        add("HugeArrayUnterminated", usda("def \"A\" {\n    float[] x = " + big + "\n}\n"));
        add("HugeArrayThenSyntaxError", usda("def \"A\" {\n    float[] x = " + big + "]\n    float y = ?\n}\n"));
        std::string points = "[" + repeat("(0,0,0), ", 300000) + "(1,1,1)]";
        add("HugeMeshIndexOutOfRange",
            usdaMesh(points, "[" + repeat("3, ", 99999) + "3]", "[" + repeat("0, 1, 2, ", 99999) + "0, 1, 300001]"),
            "outside");
    }
    // --- deep nesting: refused at the depth cap, never a stack overflow
    const int deep = 100000;
    add("DeepParens", usda("def \"A\" {\n    float x = " + repeat("(", deep) + repeat(")", deep) + "\n}\n"), "nesting");
    add("DeepBrackets", usda("def \"A\" {\n    float[] x = " + repeat("[", deep) + repeat("]", deep) + "\n}\n"),
        "nesting");
    add("DeepPrims", usda(repeat("def \"A\" {\n", deep) + repeat("}\n", deep)), "nesting");
    add("DeepPrimsUnterminated", usda(repeat("def \"A\" {\n", deep)));
    add("DeepDictionaries",
        usda("def \"A\" (\n    customData = " + repeat("{ dictionary d = ", deep) + repeat("}", deep) + "\n) {\n}\n"),
        "nesting");
    add("DeepMetadataParens", usda("def \"A\" " + repeat("(", deep) + "\n{\n}\n"));
    add("DeepVariantSets",
        usda("def \"A\" {\n" + repeat("variantSet \"v\" = {\n\"a\" {\n", deep) + repeat("}\n}\n", deep) + "}\n"),
        "nesting");
    add("DeepTimeSamples", usda("def \"A\" {\n    float x.timeSamples = { 0: " + repeat("(", deep) + "\n}\n"),
        "nesting");
    // --- bad mesh topology
    add("IndexPastPoints", usdaMesh(kTriangle, "[3]", "[0, 1, 7]"), "outside");
    add("NegativeIndex", usdaMesh(kTriangle, "[3]", "[0, 1, -1]"), "outside");
    add("CountsExceedIndices", usdaMesh(kTriangle, "[2000000000]", "[0, 1, 2]"));
    add("CountsOverflowInt", usdaMesh(kTriangle, "[2147483647, 2147483647, 6]", "[0, 1, 2]"));
    add("NegativeCount", usdaMesh(kTriangle, "[-3]", "[0, 1, 2]"));
    add("DegenerateFaceOfTwo", usdaMesh(kTriangle, "[2, 1]", "[0, 1, 2]"));
    add("FewerIndicesThanCounts", usdaMesh(kTriangle, "[3]", "[0, 1]"));
    add("NaNPoint", usdaMesh("[(0,0,0), (1,0,0), (nan,1,0)]", "[3]", "[0, 1, 2]"), "not finite", Location::Optional);
    add("InfPointSubdivided",
        usda("def Mesh \"M\" {\n    point3f[] points = [(0,0,0), (1,0,0), (inf,1,0), (0,1,0)]\n"
             "    int[] faceVertexCounts = [4]\n    int[] faceVertexIndices = [0, 1, 2, 3]\n}\n"),
        "not finite", Location::Optional);
    add("GeomSubsetIndexOutOfRange",
        usda("def Mesh \"M\" {\n    point3f[] points = " + kTriangle +
             "\n    int[] faceVertexCounts = [3]\n    int[] faceVertexIndices = [0, 1, 2]\n"
             "    uniform token subdivisionScheme = \"none\"\n"
             "    def GeomSubset \"S\" {\n        uniform token elementType = \"face\"\n"
             "        uniform token familyName = \"materialBind\"\n        int[] indices = [0, 12]\n    }\n}\n"),
        "", Location::Optional);

    // --- composition: cycles, missing layers, crate where text is expected
    auto addFiles = [&](std::string name, std::map<std::string, std::string> files, std::string named,
                        std::string needle, Location loc = Location::Required) {
        BadScene b;
        b.name = std::move(name);
        b.files = std::move(files);
        b.named = std::move(named);
        b.needle = std::move(needle);
        b.location = loc;
        v.push_back(std::move(b));
    };
    addFiles("SyntaxErrorInReferencedLayer",
             {{"scene.usda", usda("def \"A\" (references = @b.usda@) {\n}\n")},
              {"b.usda", usda("def \"B\" {\n  float x = ]\n}\n")}},
             "b.usda", "");
    addFiles("CrateNamedUsda", {{"scene.usda", "PXR-USDC" + std::string(88, '\0') + garbage(200, 4)}}, "scene.usda",
             "crate", Location::Optional);
    addFiles("CrateReferenced",
             {{"scene.usda", usda("def \"A\" (references = @b.usd@) {\n}\n")},
              {"b.usd", "PXR-USDC" + std::string(120, '\0')}},
             "b.usd", "crate", Location::Optional);
    addFiles("ReferenceToTexture",
             {{"scene.usda", usda("def \"A\" (references = @tex.png@) {\n}\n")},
              {"tex.png", "\x89PNG\r\n\x1a\n" + garbage(64, 5)}},
             "tex.png", "", Location::Optional);
    {
        BadScene b;
        b.name = "CrateAsRootUsd";
        b.files = {{"scene.usd", "PXR-USDC" + std::string(120, '\0')}};
        b.root = b.named = "scene.usd";
        b.needle = "crate";
        b.location = Location::Optional;
        v.push_back(b);
        b.name = "CrateUsdc";
        b.files = {{"scene.usdc", "PXR-USDC" + std::string(120, '\0')}};
        b.root = b.named = "scene.usdc";
        v.push_back(b);
    }
    return v;
}

// usdz packages: the package is the file named in the error.
std::vector<BadScene> badPackages() {
    std::vector<BadScene> v;
    auto add = [&](std::string name, std::string bytes, std::string named = "scene.usdz", std::string needle = "",
                   Location loc = Location::Optional) {
        BadScene b;
        b.name = std::move(name);
        b.files["scene.usdz"] = std::move(bytes);
        b.root = "scene.usdz";
        b.named = std::move(named);
        b.needle = std::move(needle);
        b.location = loc;
        v.push_back(std::move(b));
    };
    const std::string good = usdzArchive({{"root.usda", usda("def \"A\" {\n}\n")}});
    add("UsdzEmpty", "");
    add("UsdzGarbage", garbage(1000, 6));
    add("UsdzNoMembers", usdzArchive({}));
    add("UsdzTruncatedHalf", good.substr(0, good.size() / 2));
    add("UsdzTruncatedEnd", good.substr(0, good.size() - 5));
    {
        // A central directory offset past the end of the file.
        std::string b = good;
        b[b.size() - 6] = '\xff', b[b.size() - 5] = '\xff';
        add("UsdzCentralDirectoryPastEnd", b);
    }
    {
        // A member whose size runs past the end of the file (central and local headers agree).
        std::string b = usdzArchive({{"root.usda", usda("def \"A\" {\n}\n")}});
        auto cd = b.rfind(std::string("PK\x01\x02", 4));
        for (std::size_t at : {cd + 20, cd + 24}) b[at + 3] = '\x7f';
        add("UsdzMemberPastEnd", b);
    }
    {
        // A compressed member (method 8): USDZ requires stored members.
        std::string b = good;
        auto cd = b.rfind(std::string("PK\x01\x02", 4));
        b[cd + 10] = 8;
        add("UsdzCompressedMember", b);
    }
    {
        // The local header the central directory points at is not one.
        std::string b = good;
        b[0] = 'X';
        add("UsdzBadLocalHeader", b);
    }
    add("UsdzCrateRoot", usdzArchive({{"root.usdc", "PXR-USDC" + std::string(120, '\0')}}), "", "crate");
    add("UsdzSyntaxErrorInRoot", usdzArchive({{"root.usda", usda("def \"A\" {\n  float = 1\n}\n")}}),
        "scene.usdz[root.usda]", "", Location::Required);
    add("UsdzRootIsNotUsd", usdzArchive({{"texture.png", "\x89PNG\r\n\x1a\n" + garbage(64, 8)}}));
    add("UsdzNestedPackageGarbage",
        usdzArchive(
            {{"root.usda", usda("def \"A\" (references = @inner.usdz@) {\n}\n")}, {"inner.usdz", garbage(300, 9)}}),
        "", "", Location::Optional);
    return v;
}

// Authored mistakes that USD itself (pxOsd, UsdGeom) answers with a warning and a fallback, not an
// error: they must import (exit 0) and never read past what was authored.
std::vector<BadScene> warnedScenes() {
    std::vector<BadScene> v;
    auto add = [&](std::string name, std::string text, std::string = "", Location = Location::Optional) {
        BadScene b;
        b.name = std::move(name);
        b.files["scene.usda"] = std::move(text);
        v.push_back(std::move(b));
    };
    add("XformOpOrderNamesMissingOp",
        usda("def Xform \"X\" {\n    uniform token[] xformOpOrder = [\"xformOp:translate\"]\n}\n"), "",
        Location::Optional);
    add("NormalsCountMismatch",
        usdaMesh(kTriangle, "[3]", "[0, 1, 2]", "    normal3f[] normals = [(0,0,1)] (interpolation = \"vertex\")\n"),
        "", Location::Optional);
    add("UvIndicesOutOfRange",
        usdaMesh(kTriangle, "[3]", "[0, 1, 2]",
                 "    texCoord2f[] primvars:st = [(0,0), (1,0)] (interpolation = \"faceVarying\")\n"
                 "    int[] primvars:st:indices = [0, 1, 5]\n"),
        "", Location::Optional);
    add("CreaseIndexOutOfRange",
        usda("def Mesh \"M\" {\n    point3f[] points = [(0,0,0), (1,0,0), (1,1,0), (0,1,0)]\n"
             "    int[] faceVertexCounts = [4]\n    int[] faceVertexIndices = [0, 1, 2, 3]\n"
             "    int[] creaseIndices = [0, 99]\n    int[] creaseLengths = [2]\n    float[] creaseSharpnesses = "
             "[5]\n}\n"),
        "", Location::Optional);
    add("CreaseLengthsTooLong",
        usda("def Mesh \"M\" {\n    point3f[] points = [(0,0,0), (1,0,0), (1,1,0), (0,1,0)]\n"
             "    int[] faceVertexCounts = [4]\n    int[] faceVertexIndices = [0, 1, 2, 3]\n"
             "    int[] creaseIndices = [0, 1]\n    int[] creaseLengths = [2000000]\n    float[] creaseSharpnesses = "
             "[5]\n}\n"),
        "", Location::Optional);
    add("HoleIndexOutOfRange",
        usda("def Mesh \"M\" {\n    point3f[] points = [(0,0,0), (1,0,0), (1,1,0), (0,1,0)]\n"
             "    int[] faceVertexCounts = [4]\n    int[] faceVertexIndices = [0, 1, 2, 3]\n    int[] holeIndices = "
             "[7]\n}\n"),
        "", Location::Optional);
    return v;
}

// Composition errors that OpenUSD's Pcp reports and recovers from (issue 17): the arc is dropped,
// the rest composes, inspect exits 0 and the warning names the layer and line of the arc.
// `named` is the layer the warning must name ("" for none); `needle` a phrase it must contain.
std::vector<BadScene> composedScenes() {
    std::vector<BadScene> v;
    auto add = [&](std::string name, std::map<std::string, std::string> files, std::string named,
                   std::string needle) {
        BadScene b;
        b.name = std::move(name);
        b.files = std::move(files);
        b.named = std::move(named);
        b.needle = std::move(needle);
        v.push_back(std::move(b));
    };
    add("ReferenceCycle",
        {{"scene.usda", usda("def \"A\" (references = @b.usda@</A>) {\n}\n")},
         {"b.usda", usda("def \"A\" (references = @scene.usda@</A>) {\n}\n")}},
        "b.usda", "cycle");
    add("SelfReference", {{"scene.usda", usda("def \"A\" (references = @scene.usda@</A>) {\n}\n")}}, "scene.usda",
        "cycle");
    add("InternalReferenceCycle",
        {{"scene.usda", usda("def \"A\" (references = </B>) {\n}\ndef \"B\" (references = </A>) {\n}\n")}},
        "scene.usda", "cycle");
    add("InheritsCycle",
        {{"scene.usda", usda("class \"A\" (inherits = </B>) {\n}\nclass \"B\" (inherits = </A>) {\n}\ndef \"C\" "
                             "(inherits = </A>) {\n}\n")}},
        "scene.usda", "cycle");
    add("PayloadCycle",
        {{"scene.usda", usda("def \"A\" (payload = @b.usda@</A>) {\n}\n")},
         {"b.usda", usda("def \"A\" (payload = @scene.usda@</A>) {\n}\n")}},
        "b.usda", "cycle");
    add("SublayerCycle",
        {{"scene.usda", "#usda 1.0\n(\n    subLayers = [@b.usda@]\n)\n"},
         {"b.usda", "#usda 1.0\n(\n    subLayers = [@scene.usda@]\n)\n"}},
        "b.usda", "cycle");
    add("SublayerSelf", {{"scene.usda", "#usda 1.0\n(\n    subLayers = [@./scene.usda@]\n)\n"}}, "scene.usda", "cycle");
    add("MissingSublayer", {{"scene.usda", "#usda 1.0\n(\n    subLayers = [@nowhere.usda@]\n)\n"}}, "scene.usda",
        "nowhere.usda");
    add("MissingReference", {{"scene.usda", usda("def \"A\" (references = @nowhere.usda@) {\n}\n")}}, "scene.usda",
        "nowhere.usda");
    add("MissingPayload", {{"scene.usda", usda("def \"A\" (payload = @nowhere.usda@</A>) {\n}\n")}}, "scene.usda",
        "nowhere.usda");
    add("ReferenceIsADirectory",
        {{"scene.usda", usda("def \"A\" (references = @sub@) {\n}\n")}, {"sub/x.usda", usda("")}}, "scene.usda",
        "sub");
    // Many distinct referenced layers in one prim's index (a reference fan-out): Pcp's capacity
    // is 32767 nodes an index, so these compose.
    {
        std::map<std::string, std::string> files;
        std::string refs;
        for (int i = 0; i < 5000; ++i) {
            refs += (i ? ", " : "") + std::string("@l") + std::to_string(i) + ".usda@</A>";
            files["l" + std::to_string(i) + ".usda"] = usda("def \"A\" {\n}\n");
        }
        files["scene.usda"] = usda("def \"A\" (references = [" + refs + "]) {\n}\n");
        add("ReferenceFanOut", files, "", "");
    }
    {
        BadScene b;
        b.name = "UsdzMissingMemberReference";
        b.files["scene.usdz"] = usdzArchive({{"root.usda", usda("def \"A\" (references = @inner/missing.usda@) {\n}\n")}});
        b.root = "scene.usdz";
        b.named = "scene.usdz[root.usda]";
        b.needle = "missing.usda";
        v.push_back(std::move(b));
    }
    return v;
}

void PrintTo(const BadScene& b, std::ostream* os) { *os << b.name; }

class BadSceneTest : public ::testing::TestWithParam<BadScene> {};

TEST_P(BadSceneTest, InspectRefusesWithOneLine) {
    const BadScene& b = GetParam();
    const fs::path dir = test::scratchDir();
    for (const auto& [name, bytes] : b.files) {
        fs::create_directories((dir / name).parent_path());
        writeBytes(dir / name, bytes);
    }
    // An empty `named` means either layer of a two-layer cycle may be the one reported.
    const fs::path root = dir / b.root;
    RunResult r = runHeliograph({"inspect", root.string()});
    EXPECT_EQ(r.out, "") << describe(r);
    fs::path named = dir / b.named;
    if (b.named.empty()) {
        named = root;
        for (const auto& [name, bytes] : b.files)
            if (r.err.find((dir / name).string() + ":") != std::string::npos) named = dir / name;
    }
    Diagnostic d = expectRefusal(r, named, b.location);
    if (!b.needle.empty()) EXPECT_NE(d.message.find(b.needle), std::string::npos) << d.message;
    // --json refuses the same way.
    RunResult j = runHeliograph({"inspect", "--json", root.string()});
    EXPECT_EQ(j.out, "") << describe(j);
    EXPECT_EQ(j.status, 2) << describe(j);
    EXPECT_EQ(j.err, r.err);
}

INSTANTIATE_TEST_SUITE_P(Robustness, BadSceneTest, ::testing::ValuesIn(badScenes()),
                         [](const auto& info) { return info.param.name; });
class WarnedSceneTest : public ::testing::TestWithParam<BadScene> {};

TEST_P(WarnedSceneTest, InspectImportsWithAWarning) {
    const BadScene& b = GetParam();
    const fs::path dir = test::scratchDir();
    writeBytes(dir / "scene.usda", b.files.at("scene.usda"));
    RunResult r = runHeliograph({"inspect", (dir / "scene.usda").string()});
    EXPECT_EQ(r.status, 0) << describe(r);
    EXPECT_EQ(r.err.find("error"), std::string::npos) << describe(r);
}

INSTANTIATE_TEST_SUITE_P(Robustness, WarnedSceneTest, ::testing::ValuesIn(warnedScenes()),
                         [](const auto& info) { return info.param.name; });

class ComposedSceneTest : public ::testing::TestWithParam<BadScene> {};

TEST_P(ComposedSceneTest, InspectComposesAndWarnsAtTheArc) {
    const BadScene& b = GetParam();
    const fs::path dir = test::scratchDir();
    for (const auto& [name, bytes] : b.files) {
        fs::create_directories((dir / name).parent_path());
        writeBytes(dir / name, bytes);
    }
    RunResult r = runHeliograph({"inspect", (dir / b.root).string()});
    EXPECT_EQ(r.status, 0) << describe(r);
    if (b.named.empty()) return;
    // "  FILE:LINE:COL: message" in the warnings section.
    const std::string prefix = (dir / b.named).string() + ":";
    auto at = r.out.find(prefix);
    ASSERT_NE(at, std::string::npos) << describe(r);
    std::string line = r.out.substr(at, r.out.find('\n', at) - at);
    EXPECT_TRUE(std::isdigit(static_cast<unsigned char>(line[prefix.size()]))) << line;
    EXPECT_NE(line.find(b.needle), std::string::npos) << line;
}

INSTANTIATE_TEST_SUITE_P(Robustness, ComposedSceneTest, ::testing::ValuesIn(composedScenes()),
                         [](const auto& info) { return info.param.name; });
INSTANTIATE_TEST_SUITE_P(RobustnessUsdz, BadSceneTest, ::testing::ValuesIn(badPackages()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace heliograph::robustness
