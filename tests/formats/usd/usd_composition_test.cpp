#include "formats/usd/stage.h"
#include "pipeline/core/error.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>

using namespace heliograph;
using namespace heliograph::usd;

namespace {
std::string data(const std::string& name) { return (test::testData() / "usd" / "composition" / name).string(); }

double number(const Stage& stage, const std::string& prim, const std::string& attr) {
    const Prim* p = stage.find(SdfPath(prim));
    EXPECT_TRUE(p) << prim;
    if (!p) return -1;
    const Value* v = stage.attribute(*p, attr);
    double d = -1;
    EXPECT_TRUE(v && v->asDouble(d)) << prim << "." << attr;
    return d;
}

std::vector<std::string> strings(const std::vector<SdfPath>& paths) {
    std::vector<std::string> out;
    for (auto& p : paths) out.push_back(p.str());
    return out;
}
}  // namespace

TEST(usdComposition, SublayerOrderAndAssetAnchoring) {
    auto stage = Stage::open(data("sublayer_root.usda"));
    EXPECT_EQ(number(*stage, "/World", "value"), 2);     // the first sublayer is stronger
    EXPECT_EQ(number(*stage, "/World", "weakOnly"), 3);
    EXPECT_EQ(number(*stage, "/World", "rootOnly"), 1);
    EXPECT_EQ(stage->upAxis(), "Z");
    EXPECT_EQ(stage->metersPerUnit(), 1.0);
    const Prim* world = stage->find(SdfPath("/World"));
    ASSERT_TRUE(world);
    EXPECT_EQ(world->typeName, "Xform");
    EXPECT_EQ(world->specifier, Specifier::Def);
    EXPECT_EQ(world->opinions.size(), 3u);
    EXPECT_EQ(world->opinions.front().layer->path, data("sublayer_root.usda"));
    // The asset path resolves against the sublayer that authored it, not the root.
    const Layer* layer = nullptr;
    const Value* tex = stage->attribute(*world, "tex", nullptr, &layer);
    ASSERT_TRUE(tex && layer);
    EXPECT_EQ(stage->resolveAsset(*tex, *layer), data("sub/textures/wood.png"));
}

TEST(usdComposition, ExternalReferenceByDefaultPrimAndPath) {
    auto stage = Stage::open(data("references.usda"));
    EXPECT_EQ(number(*stage, "/World/ByDefaultPrim", "level"), 1);
    EXPECT_TRUE(stage->find(SdfPath("/World/ByDefaultPrim/Looks/Gold")));
    EXPECT_EQ(stage->find(SdfPath("/World/ByDefaultPrim"))->typeName, "Xform");
    EXPECT_EQ(number(*stage, "/World/ByPath", "level"), 9);  // local opinion beats the reference
    EXPECT_FALSE(stage->find(SdfPath("/World/ByPath/Looks")));
}

TEST(usdComposition, InternalReference) {
    auto stage = Stage::open(data("references.usda"));
    EXPECT_EQ(number(*stage, "/World/Internal", "fromTemplate"), 5);
    EXPECT_TRUE(stage->find(SdfPath("/World/Internal/Child")));
}

TEST(usdComposition, PayloadIsLoaded) {
    auto stage = Stage::open(data("references.usda"));
    EXPECT_EQ(number(*stage, "/World/WithPayload", "level"), 7);
}

TEST(usdComposition, VariantSelectionNestedAndAcrossArcs) {
    auto stage = Stage::open(data("variants.usda"));
    const Prim* geo = stage->find(SdfPath("/Model/Geo"));
    ASSERT_TRUE(geo);
    EXPECT_EQ(geo->typeName, "Sphere");
    EXPECT_EQ(number(*stage, "/Model/Geo", "radius"), 1);  // nested selection authored in the variant
    // The referencing prim's selection for the nested set wins over the one inside the variant.
    EXPECT_EQ(number(*stage, "/Referencing/Geo", "radius"), 3);
}

TEST(usdComposition, VariantSelectionOverrideFromOptions) {
    StageOptions options;
    options.variantSelections["shape"] = "square";
    auto stage = Stage::open(data("variants.usda"), options);
    EXPECT_EQ(stage->find(SdfPath("/Model/Geo"))->typeName, "Cube");
    options.variantSelections = {{"detail", "high"}};
    stage = Stage::open(data("variants.usda"), options);
    EXPECT_EQ(number(*stage, "/Model/Geo", "radius"), 3);
}

TEST(usdComposition, InheritsFromClass) {
    auto stage = Stage::open(data("inherits.usda"));
    EXPECT_EQ(number(*stage, "/Instance", "fromClass"), 1);
    EXPECT_EQ(number(*stage, "/Instance", "shared"), 2);
    EXPECT_TRUE(stage->find(SdfPath("/Instance/ClassChild")));
    const Prim* base = stage->find(SdfPath("/_Base"));
    ASSERT_TRUE(base);
    EXPECT_TRUE(base->abstract);
    EXPECT_TRUE(stage->find(SdfPath("/_Base/ClassChild"))->abstract);
}

TEST(usdComposition, OverAndActive) {
    auto over = Stage::open(data("over_root.usda"));
    EXPECT_EQ(number(*over, "/Thing", "v"), 5);
    EXPECT_EQ(number(*over, "/Thing", "baseOnly"), 2);
    EXPECT_EQ(over->find(SdfPath("/Thing"))->typeName, "Xform");
    EXPECT_EQ(over->find(SdfPath("/Thing"))->specifier, Specifier::Def);
    auto stage = Stage::open(data("inherits.usda"));
    const Prim* onlyOver = stage->find(SdfPath("/OnlyOver"));
    ASSERT_TRUE(onlyOver);
    EXPECT_EQ(onlyOver->specifier, Specifier::Over);
    EXPECT_EQ(stage->find(SdfPath("/OnlyOver/Inner"))->specifier, Specifier::Def);
    const Prim* inactive = stage->find(SdfPath("/Inactive"));
    ASSERT_TRUE(inactive);
    bool active = true;
    ASSERT_TRUE(stage->primField(*inactive, "active"));
    stage->primField(*inactive, "active")->asBool(active);
    EXPECT_FALSE(active);
}

TEST(usdComposition, ListOpDeletePrependAppend) {
    auto stage = Stage::open(data("listops.usda"));
    const Prim* t = stage->find(SdfPath("/Target"));
    ASSERT_TRUE(t);
    EXPECT_EQ(strings(stage->relationshipTargets(*t, "items")), (std::vector<std::string>{"/P", "/A", "/C", "/Z"}));
    const Prim* e = stage->find(SdfPath("/Explicit"));
    EXPECT_EQ(strings(stage->relationshipTargets(*e, "items")), std::vector<std::string>{"/A"});
}

TEST(usdComposition, ApplyListOpSemantics) {
    ListOp op;
    op.prepended = {Token{"x"}};
    op.appended = {Token{"a"}};
    op.deleted = {Token{"b"}};
    ValueList weaker{Token{"a"}, Token{"b"}, Token{"c"}};
    auto out = applyListOp(op, weaker);
    ASSERT_EQ(out.size(), 3u);
    EXPECT_EQ(out[0].get<Token>()->str, "x");
    EXPECT_EQ(out[1].get<Token>()->str, "c");
    EXPECT_EQ(out[2].get<Token>()->str, "a");  // appending an existing item moves it to the end
    ListOp expl;
    expl.isExplicit = true;
    expl.explicitItems = {Token{"only"}};
    EXPECT_EQ(applyListOp(expl, weaker).size(), 1u);
}

TEST(usdComposition, RelationshipAndConnectionTargetsAreTranslated) {
    auto stage = Stage::open(data("relationships_root.usda"));
    const Prim* body = stage->find(SdfPath("/World/Asset/Body"));
    ASSERT_TRUE(body);
    EXPECT_EQ(strings(stage->relationshipTargets(*body, "material:binding")),
              std::vector<std::string>{"/World/Asset/Looks/Gold"});
    EXPECT_EQ(strings(stage->connections(*body, "outputs:x")),
              std::vector<std::string>{"/World/Asset/Looks/Gold.outputs:surface"});
}

// Pcp reports a cycle and drops the arc that closes it; the rest composes.
TEST(usdComposition, ReferenceCycleIsALocatedWarning) {
    auto stage = Stage::open(data("cycle_a.usda"));
    ASSERT_TRUE(stage->find(SdfPath("/A")));
    ASSERT_FALSE(stage->warnings().empty());
    const std::string& w = stage->warnings().front();
    EXPECT_NE(w.find("cycle"), std::string::npos) << w;
    EXPECT_NE(w.find("cycle_b.usda:4:18:"), std::string::npos) << w;  // the arc that closes the loop
}

TEST(usdComposition, MissingLayerIsAWarningNamingTheReferencingFileAndLine) {
    auto stage = Stage::open(data("missing_layer.usda"));
    EXPECT_TRUE(stage->find(SdfPath("/World/Broken")));
    ASSERT_EQ(stage->warnings().size(), 1u);
    const std::string& w = stage->warnings().front();
    EXPECT_EQ(w.rfind(data("missing_layer.usda") + ":6:22:", 0), 0u) << w;
    EXPECT_NE(w.find("does_not_exist.usda"), std::string::npos) << w;
}

TEST(usdComposition, SdfPathOperations) {
    SdfPath p("/A{v=s}B.attr");
    EXPECT_EQ(p.primPath().str(), "/A{v=s}B");
    EXPECT_EQ(p.propertyName(), "attr");
    EXPECT_EQ(p.stripVariantSelections().str(), "/A/B.attr");
    EXPECT_EQ(SdfPath("/A{v=s}").appendChild("C").str(), "/A{v=s}C");
    EXPECT_EQ(SdfPath("/A/B/C").replacePrefix(SdfPath("/A/B"), SdfPath("/X")).str(), "/X/C");
    EXPECT_EQ(SdfPath("/A/B.p").replacePrefix(SdfPath("/A"), SdfPath("/")).str(), "/B.p");
    EXPECT_EQ(SdfPath("../Sib").makeAbsolute(SdfPath("/A/B")).str(), "/A/Sib");
    EXPECT_EQ(SdfPath("Kid.x").makeAbsolute(SdfPath("/A")).str(), "/A/Kid.x");
    EXPECT_FALSE(SdfPath("/AB").hasPrefix(SdfPath("/A")));
    EXPECT_TRUE(SdfPath("/A/B").hasPrefix(SdfPath("/A")));
}
