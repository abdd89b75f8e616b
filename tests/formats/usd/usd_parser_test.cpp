#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "formats/usd/parser.h"
#include "pipeline/core/error.h"

using namespace heliograph;
using namespace heliograph::usd;

namespace {
std::shared_ptr<Layer> parse(const std::string& text) { return parseUsda(text, "test.usda"); }

// Parses `text` expecting an InputError at line:column whose message contains `needle`.
void expectError(const std::string& text, int line, int column, const std::string& needle) {
    try {
        parse(text);
        FAIL() << "no error for:\n" << text;
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().file, "test.usda");
        EXPECT_EQ(e.where().line, line) << e.what();
        EXPECT_EQ(e.where().column, column) << e.what();
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
}
}  // namespace

TEST(usdParser, LayerMetadataAndFallbacks) {
    auto l = parse(R"(#usda 1.0
(
    "A doc string"
    defaultPrim = "World"
    upAxis = "Z"
    metersPerUnit = 1
    timeCodesPerSecond = 30
    customLayerData = { string creator = "me"; dictionary nested = { int n = 2 } }
    hide_in_stage_window = false
    subLayers = [@a.usda@ (offset = 10; scale = 2), @b.usda@]
)
)");
    EXPECT_EQ(l->defaultPrim(), "World");
    std::string s;
    ASSERT_TRUE(l->meta("upAxis")->asString(s));
    EXPECT_EQ(s, "Z");
    double d;
    ASSERT_TRUE(l->meta("metersPerUnit")->asDouble(d));
    EXPECT_EQ(d, 1.0);
    EXPECT_TRUE(l->meta("doc"));
    EXPECT_TRUE(l->meta("hide_in_stage_window"));  // unknown metadata is kept
    const Dictionary* cld = l->meta("customLayerData")->dictionary();
    ASSERT_TRUE(cld);
    ASSERT_TRUE(cld->find("nested") && cld->find("nested")->dictionary());
    auto subs = l->meta("subLayers")->asStringList();
    ASSERT_EQ(subs.size(), 2u);
    EXPECT_EQ(subs[0], "a.usda");
    ASSERT_EQ(l->subLayerPos.size(), 2u);
    EXPECT_EQ(l->subLayerPos[0].line, 10);
}

TEST(usdParser, PrimsPropertiesAndValues) {
    auto l = parse(R"(#usda 1.0
def Xform "World" (
    kind = "group"
    prepend apiSchemas = ["MaterialBindingAPI"]
)
{
    // comment
    /* block
       comment */
    custom uniform token[] names = ["a", 'b', """c
d"""]
    double3 xformOp:translate = (1, -2.5, 3e2)
    float3[] primvars:st:indices = [(1, 2, 3), (4, 5, 6)] (interpolation = "faceVarying"; elementSize = 1)
    int[] idx = [1, 2, -3]
    double negZero = -0
    float big = inf
    float nope = None
    matrix4d xformOp:transform = ((1,0,0,0),(0,1,0,0),(0,0,1,0),(5,6,7,1))
    string esc = "tab\tquote\" hex\x41 oct\101"
    asset file = @@@weird@path@@@
    asset quoted = "tex.png"
    rel material:binding = </World/Looks/M>
    rel many = [<Child>, <../Other>]
    token outputs:surface.connect = <.outputs:x>
    float anim.timeSamples = { 2: 5, 1: 4.5, }
    def "Child" {}
}
)");
    const Spec* world = l->spec(SdfPath("/World"));
    ASSERT_TRUE(world);
    EXPECT_EQ(world->typeName, "Xform");
    EXPECT_EQ(world->specifier, Specifier::Def);
    EXPECT_EQ(world->primChildren, std::vector<std::string>{"Child"});
    std::string s;
    ASSERT_TRUE(world->field("kind")->asString(s));
    EXPECT_EQ(s, "group");
    ASSERT_TRUE(world->field("apiSchemas")->listOp());
    EXPECT_EQ(world->field("apiSchemas")->listOp()->prepended.size(), 1u);

    auto attr = [&](const std::string& n) { return l->spec(SdfPath("/World." + n)); };
    ASSERT_TRUE(attr("names"));
    EXPECT_EQ(attr("names")->typeName, "token[]");
    auto names = attr("names")->field("default")->asStringList();
    ASSERT_EQ(names.size(), 3u);
    EXPECT_EQ(names[2], "c\nd");
    EXPECT_EQ(attr("names")->field("variability")->get<Token>()->str, "uniform");
    const NumArray* t = attr("xformOp:translate")->field("default")->numbers();
    ASSERT_TRUE(t && t->tuple);
    EXPECT_EQ(t->data, (std::vector<double>{1, -2.5, 300}));
    const NumArray* st = attr("primvars:st:indices")->field("default")->numbers();
    EXPECT_EQ(st->width, 3);
    EXPECT_EQ(st->size(), 2u);
    EXPECT_TRUE(attr("primvars:st:indices")->field("interpolation"));
    EXPECT_EQ(*attr("idx")->field("default")->numbers()->data.rbegin(), -3);
    EXPECT_TRUE(attr("negZero")->field("default")->get<double>());  // -0 stays a double
    EXPECT_TRUE(std::isinf(*attr("big")->field("default")->get<double>()));
    EXPECT_TRUE(attr("nope")->field("default")->isNone());
    EXPECT_EQ(attr("xformOp:transform")->field("default")->numbers()->data.size(), 16u);
    EXPECT_EQ(*attr("esc")->field("default")->get<std::string>(), "tab\tquote\" hexA octA");
    EXPECT_EQ(attr("file")->field("default")->get<AssetPath>()->authored, "weird@path");
    ASSERT_TRUE(attr("quoted")->field("default")->asString(s));
    EXPECT_EQ(s, "tex.png");
    auto targets = attr("many")->field("targetPaths")->listOp()->explicitItems;
    ASSERT_EQ(targets.size(), 2u);
    EXPECT_EQ(targets[0].get<SdfPath>()->str(), "/World/Child");
    EXPECT_EQ(targets[1].get<SdfPath>()->str(), "/Other");
    auto conn = attr("outputs:surface")->field("connectionPaths")->listOp()->explicitItems;
    EXPECT_EQ(conn[0].get<SdfPath>()->str(), "/World.outputs:x");
    const TimeSamples* ts = attr("anim")->field("timeSamples")->timeSamples();
    ASSERT_TRUE(ts);
    ASSERT_EQ(ts->samples.size(), 2u);
    EXPECT_EQ(ts->samples[0].time, 1.0);
}

TEST(usdParser, ArcsAndVariants) {
    auto l = parse(R"(#sdf 1.4.32
def "A" (
    references = [@a.usda@</X> (offset = 1), </Local>, @b.usda@]
    delete inherits = </C>
    payload = None
    variants = { string v = "one" }
    variantSets = ["v"]
)
{
    variantSet "v" = {
        "one" (kind = "component") { def "InOne" {} }
        "two" {}
    }
    reorder nameChildren = ["InOne"]
}
)");
    const Spec* a = l->spec(SdfPath("/A"));
    ASSERT_TRUE(a);
    const ListOp* refs = a->field("references")->listOp();
    ASSERT_TRUE(refs && refs->isExplicit);
    ASSERT_EQ(refs->explicitItems.size(), 3u);
    const Reference* r0 = refs->explicitItems[0].get<Reference>();
    EXPECT_EQ(r0->assetPath, "a.usda");
    EXPECT_EQ(r0->primPath.str(), "/X");
    EXPECT_EQ(r0->offset, 1.0);
    EXPECT_EQ(r0->line, 3);
    EXPECT_TRUE(refs->explicitItems[1].get<Reference>()->assetPath.empty());
    EXPECT_EQ(a->field("inherits")->listOp()->deleted.size(), 1u);
    EXPECT_TRUE(a->field("payload")->listOp()->isExplicit);
    EXPECT_EQ(a->variantSetChildren, std::vector<std::string>{"v"});
    EXPECT_TRUE(l->spec(SdfPath("/A{v=one}")));
    EXPECT_TRUE(l->spec(SdfPath("/A{v=one}InOne")));
    EXPECT_TRUE(l->spec(SdfPath("/A{v=two}")));
    EXPECT_TRUE(l->spec(SdfPath("/A{v=one}"))->field("kind"));
}

// Relocates in both syntaxes: layer metadata (Sdf's layerRelocates, absolute paths, `<>` for
// "nowhere") and the legacy prim metadata (paths relative to the prim).
TEST(usdParser, RelocatesInLayerAndPrimMetadata) {
    auto l = parse(R"(#usda 1.0
(
    relocates = {
        </A/B>: </A/C>,
        </A/D>: <>,
    }
)
def "A" (
    relocates = { <X/Y>: <Z> }
)
{
}
)");
    const Value* layerRelocates = l->meta("layerRelocates");
    ASSERT_TRUE(layerRelocates);
    const List* pairs = layerRelocates->get<List>();
    ASSERT_TRUE(pairs);
    ASSERT_EQ(pairs->items.size(), 2u);
    const List* first = pairs->items[0].get<List>();
    EXPECT_EQ(first->items[0].get<SdfPath>()->str(), "/A/B");
    EXPECT_EQ(first->items[1].get<SdfPath>()->str(), "/A/C");
    EXPECT_TRUE(pairs->items[1].get<List>()->items[1].get<SdfPath>()->empty());
    EXPECT_EQ(l->metadataPos.at("layerRelocates").line, 3);
    const List* prim = l->spec(SdfPath("/A"))->field("relocates")->get<List>();
    ASSERT_EQ(prim->items.size(), 1u);
    EXPECT_EQ(prim->items[0].get<List>()->items[0].get<SdfPath>()->str(), "/A/X/Y");
    EXPECT_EQ(prim->items[0].get<List>()->items[1].get<SdfPath>()->str(), "/A/Z");
    expectError("#usda 1.0\n(\n    relocates = { </A/B> </A/C> }\n)\n", 3, 26, "expected ':'");
}

TEST(usdParser, ErrorUnterminatedString) {
    expectError("#usda 1.0\ndef \"A\" {\n    string s = \"abc\n}\n", 3, 16, "unterminated string");
}

TEST(usdParser, ErrorUnterminatedBlock) {
    expectError("#usda 1.0\ndef \"A\" {\n    def \"B\" {\n    }\n", 5, 1, "unterminated block");
}

TEST(usdParser, ErrorWrongValueType) {
    expectError("#usda 1.0\ndef \"A\" {\n    int count = \"three\"\n}\n", 3, 17, "wrong value type");
    expectError("#usda 1.0\ndef \"A\" {\n    float3 p = (1, 2)\n}\n", 3, 16, "wrong value type");
    expectError("#usda 1.0\ndef \"A\" {\n    point3f[] p = [1, 2]\n}\n", 3, 19, "wrong value type");
}

// Values in arrays and tuples are separated by one ','; a trailing ',' is accepted.
TEST(usdParser, ErrorMissingOrDoubledComma) {
    expectError("#usda 1.0\ndef \"A\" {\n    int[] i = [1 2]\n}\n", 3, 18, "between array values");
    expectError("#usda 1.0\ndef \"A\" {\n    double3 v = (1 2 3)\n}\n", 3, 20, "between tuple values");
    expectError("#usda 1.0\ndef \"A\" {\n    string[] s = [\"a\" \"b\"]\n}\n", 3, 23, "between array values");
    expectError("#usda 1.0\ndef \"A\" {\n    int[] i = [1,, 2]\n}\n", 3, 18, "a value before ','");
    EXPECT_NO_THROW(parseUsda("#usda 1.0\ndef \"A\" {\n    int[] i = [1, 2,]\n}\n", "trailing.usda"));
}

TEST(usdParser, ErrorBadToken) {
    expectError("#usda 1.0\ndef \"A\" {\n    int x = 1 $\n}\n", 3, 15, "unexpected character '$'");
    expectError("#usda 1.0\nfoo \"A\" {}\n", 2, 1, "unexpected 'foo'");
}

TEST(usdParser, ErrorMissingHeaderAndCrate) {
    expectError("def \"A\" {}\n", 1, 1, "#usda");
    try {
        parse(std::string("PXR-USDC") + std::string(80, '\0'));
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("a binary USD (crate) file, not usda text"), std::string::npos);
    }
}

TEST(usdParser, NestingDepthIsCapped) {
    std::string deep = "#usda 1.0\ndef \"A\" {\n    int[] x = " + std::string(100000, '[');
    expectError(deep, 3, 15 + kMaxNestingDepth - 1, "nesting deeper");
    std::string prims = "#usda 1.0\n";
    for (int i = 0; i < 2000; ++i) prims += "def \"P\" {\n";
    EXPECT_THROW(parse(prims), InputError);
}

TEST(usdParser, LargeArrayParsesQuickly) {
    std::string text = "#usda 1.0\ndef Mesh \"M\" {\n    point3f[] points = [";
    const int n = 200000;
    for (int i = 0; i < n; ++i) text += "(0.125, -1.5, 3.25e1), ";
    text += "]\n}\n";
    auto l = parse(text);
    const NumArray* p = l->spec(SdfPath("/M.points"))->field("default")->numbers();
    ASSERT_EQ(p->size(), static_cast<std::size_t>(n));
    EXPECT_EQ(p->data[3 * (n - 1) + 2], 32.5);
}

// Attribute and dictionary types are OpenUSD's registered value type names (standard and legacy);
// anything else is refused at the type, as OpenUSD's "Unrecognized value typename".
TEST(usdParser, ErrorUnknownTypeName) {
    expectError("#usda 1.0\ndef \"A\" {\n    flaot x = 1\n}\n", 3, 5,
                "unknown value type 'flaot' (did you mean 'float'?)");
    expectError("#usda 1.0\ndef \"A\" {\n    colour3f[] c = [(1, 0, 0)]\n}\n", 3, 5,
                "unknown value type 'colour3f[]' (did you mean 'color3f[]'?)");
    expectError("#usda 1.0\ndef \"A\" {\n    custom uniform quaternion q\n}\n", 3, 20,
                "unknown value type 'quaternion'");
    expectError("#usda 1.0\ndef \"A\" {\n    point2f p = (1, 2)\n}\n", 3, 5, "unknown value type 'point2f'");
    expectError("#usda 1.0\ndef \"A\" {\n    opaque[] o\n}\n", 3, 5, "unknown value type 'opaque[]'");
    expectError("#usda 1.0\ndef \"A\" {\n    dictionary d = {}\n}\n", 3, 5, "unknown value type 'dictionary'");
    expectError("#usda 1.0\ndef \"A\" {\n    float x.timeSamples = { 0: 1 }\n    flot y.connect = </A.x>\n}\n", 4, 5,
                "unknown value type 'flot'");
    expectError("#usda 1.0\ndef \"A\" (\n    customData = { strnig s = \"a\" }\n) {\n}\n", 3, 20,
                "unknown value type 'strnig' (did you mean 'string'?)");
    expectError("#usda 1.0\ndef \"A\" (\n    assetInfo = { dictionary d = { intt n = 1 } }\n) {\n}\n", 3, 36,
                "unknown value type 'intt'");
}

TEST(usdParser, AcceptsEveryRegisteredTypeName) {
    std::string text =
        "#usda 1.0\ndef \"A\" (\n    customData = { dictionary d = { int64 i = 1 }; token[] t = [\"a\"] }\n) {\n";
    const char* types[] = {"bool", "uchar", "int", "uint", "int64", "uint64", "half", "float", "double", "timecode",
                           "string", "token", "asset", "double2", "double3", "double4", "float2", "float3", "float4",
                           "half2", "half3", "half4", "int2", "int3", "int4", "point3h", "point3f", "point3d",
                           "vector3h", "vector3f", "vector3d", "normal3h", "normal3f", "normal3d", "color3h", "color3f",
                           "color3d", "color4h", "color4f", "color4d", "quath", "quatf", "quatd", "matrix2d",
                           "matrix3d", "matrix4d", "frame4d", "texCoord2h", "texCoord2f", "texCoord2d", "texCoord3h",
                           "texCoord3f", "texCoord3d", "pathExpression",
                           // legacy names, still in real files
                           "Vec2i", "Vec3i", "Vec4i", "Vec2h", "Vec2f", "Vec2d", "Vec3h", "Vec3f", "Vec3d", "Vec4h",
                           "Vec4f", "Vec4d", "Point", "PointFloat", "Normal", "NormalFloat", "Vector", "VectorFloat",
                           "Color", "ColorFloat", "Quath", "Quatf", "Quatd", "Matrix2d", "Matrix3d", "Matrix4d",
                           "Frame", "Transform", "PointIndex", "EdgeIndex", "FaceIndex"};
    int n = 0;
    for (const char* t : types) {
        text += fmt::format("    {} a{}\n    uniform {}[] b{}\n", t, n, t, n);
        ++n;
    }
    text +=
        "    opaque o\n    custom group g\n    rel r\n    Vec3f v = (1, 2, 3)\n    PointIndex[] i = [0, 1]\n"
        "    custom Matrix4d m = ((1,0,0,0),(0,1,0,0),(0,0,1,0),(0,0,0,1))\n}\n";
    auto l = parse(text);
    EXPECT_EQ(l->spec(SdfPath("/A.b0"))->typeName, "bool[]");
    EXPECT_EQ(l->spec(SdfPath("/A.v"))->field("default")->numbers()->width, 3);
    EXPECT_TRUE(l->spec(SdfPath("/A.o")));
}

// The header: #usda MAJOR.MINOR[.PATCH]; OpenUSD reads 1.0 and 1.1 (and the legacy #sdf 1.4.32).
TEST(usdParser, ErrorUnsupportedOrMalformedVersion) {
    expectError("#usda 9.9\ndef \"A\" {}\n", 1, 7, "unsupported usda version '9.9'");
    expectError("#usda 2.0\n", 1, 7, "unsupported usda version '2.0'");
    expectError("#usda 0.9\n", 1, 7, "unsupported usda version '0.9'");
    expectError("#usda 1.2\n", 1, 7, "unsupported usda version '1.2'");
    expectError("#usda   1.9.0\n", 1, 9, "unsupported usda version '1.9.0'");
    expectError("#usda 1\n", 1, 7, "malformed usda version '1'");
    expectError("#usda 1.0x\n", 1, 7, "malformed usda version '1.0x'");
    expectError("#usda 1.0.\n", 1, 7, "malformed usda version '1.0.'");
    expectError("#usda 1.256\n", 1, 7, "malformed usda version '1.256'");
    expectError("#usda one\n", 1, 7, "malformed usda version 'one'");
    expectError("#usda\ndef \"A\" {}\n", 1, 6, "missing usda version");
    expectError("#usda1.0\n", 1, 1, "#usda 1.0");
    expectError("#sdf 1.4.33\n", 1, 1, "#usda 1.0");
}

TEST(usdParser, AcceptsTheVersionsOpenUsdReads) {
    for (const char* header : {"#usda 1.0\n", "#usda 1.1\n", "#usda 1.0.7\n", "#usda 1.00\n", "#usda 1.0   \n",
                               "#usda\t1.0\r\n", "#usda 1.0 written by hand\n", "#sdf 1.4.32\n", "#usda 1.0"}) {
        EXPECT_NO_THROW(parse(std::string(header) + (std::string(header).back() == '\n' ? "def \"A\" {}\n" : "")))
            << header;
    }
}

// Integer literals must fit the declared type (OpenUSD's numeric_cast), and be integers.
TEST(usdParser, ErrorIntegerOutOfRangeOrNotAnInteger) {
    auto attr = [](const std::string& decl) { return "#usda 1.0\ndef \"A\" {\n    " + decl + "\n}\n"; };
    expectError(attr("int x = 99999999999999999999"), 3, 13,
                "integer 99999999999999999999 is out of range for 'x' (int");
    expectError(attr("int x = 2147483648"), 3, 13, "out of range");
    expectError(attr("int x = -2147483649"), 3, 13, "out of range");
    expectError(attr("uchar c = 256"), 3, 15, "out of range for 'c' (uchar: 0..255)");
    expectError(attr("uint u = -1"), 3, 14, "out of range for 'u' (uint");
    expectError(attr("int64 i = 9223372036854775808"), 3, 15, "out of range");
    expectError(attr("uint64 i = 18446744073709551616"), 3, 16, "out of range");
    expectError(attr("int[] faceVertexIndices = [0, 1, 3000000000]"), 3, 38, "out of range for 'faceVertexIndices'");
    expectError(attr("int3 v = (1, 2, 4294967296)"), 3, 21, "out of range");
    expectError(attr("PointIndex[] i = [0, -2147483649]"), 3, 26, "out of range");
    expectError(attr("int x = 1.5"), 3, 13, "expected an integer for 'x' (int), got 1.5");
    expectError(attr("int[] x = [1, 2e3]"), 3, 19, "expected an integer");
    expectError(attr("int x = inf"), 3, 13, "expected an integer");
    expectError(attr("int x.timeSamples = { 0: 1, 10: 5000000000 }"), 3, 37, "out of range");
    expectError("#usda 1.0\ndef \"A\" (\n    customData = { int n = 99999999999 }\n) {\n}\n", 3, 28,
                "out of range for 'n'");
}

TEST(usdParser, IntegerLimitsAndNonIntegerTypesParse) {
    auto l = parse(
        "#usda 1.0\ndef \"A\" {\n    int a = -2147483648\n    int b = 2147483647\n    uchar c = 255\n"
        "    uint d = 4294967295\n    int64 e = -9223372036854775808\n    uint64 f = 18446744073709551615\n"
        "    uint g = -0\n    float h = 99999999999999999999\n    double i = 1e400\n    half j = 3\n"
        "    int[] k = [+7, -7]\n    bool l = 1\n    int m.timeSamples = { 1.5: 3 }\n}\n");
    EXPECT_EQ(*l->spec(SdfPath("/A.a"))->field("default")->get<std::int64_t>(), -2147483648LL);
    EXPECT_EQ(*l->spec(SdfPath("/A.e"))->field("default")->get<std::int64_t>(),
              std::numeric_limits<std::int64_t>::min());
    EXPECT_EQ(*l->spec(SdfPath("/A.h"))->field("default")->get<double>(), 1e20);
    EXPECT_EQ(l->spec(SdfPath("/A.k"))->field("default")->numbers()->data, (std::vector<double>{7, -7}));
}
