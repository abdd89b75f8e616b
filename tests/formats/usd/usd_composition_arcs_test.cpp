// Composition features beyond plain references (issue 17): relocates in both syntaxes, implied
// inherits, instancing, variant selections from anywhere in the index, reorder statements,
// expression variables, session layers, variant fallbacks, #sdf layers and recoverable errors.
// The Pcp museum test checks the same machinery against OpenUSD's records; these pin the Stage
// options and the located warnings.
#include <gtest/gtest.h>

#include <fstream>

#include "formats/usd/stage.h"
#include "pipeline/core/error.h"
#include "tests/support/test_paths.h"

using namespace heliograph;
using namespace heliograph::usd;
namespace fs = std::filesystem;

namespace {
struct Scene {
    fs::path dir = test::scratchDir();
    std::string write(const std::string& name, const std::string& text) {
        fs::path p = dir / name;
        fs::create_directories(p.parent_path());
        std::ofstream(p) << text;
        return p.string();
    }
};

std::vector<std::string> childNames(const Stage& stage, const std::string& path) {
    std::vector<std::string> out;
    if (const Prim* p = stage.find(SdfPath(path)))
        for (int c : p->children) out.push_back(stage.prims()[c].name);
    return out;
}

std::vector<std::string> stackOf(const Stage& stage, const std::string& path) {
    std::vector<std::string> out;
    if (const Prim* p = stage.find(SdfPath(path)))
        for (auto& op : p->opinions) out.push_back(fs::path(op.layer->path).filename().string() + " " + op.path.str());
    return out;
}

bool anyWarning(const Stage& stage, const std::string& needle) {
    for (auto& w : stage.warnings())
        if (w.find(needle) != std::string::npos) return true;
    return false;
}
}  // namespace

// Layer-metadata relocates and the legacy prim-metadata form move a referenced prim; the
// source's name is prohibited where it was.
TEST(usdCompositionArcs, RelocatesInBothSyntaxes) {
    Scene s;
    s.write("rig.usda",
            "#usda 1.0\ndef \"Rig\" {\n    def \"Inner\" {\n        def \"Anim\" {\n"
            "            double x = 1\n        }\n    }\n}\n");
    std::string layer = s.write("layer.usda",
                                "#usda 1.0\n(\n    relocates = {\n        </Char/Inner/Anim>: </Char/Anim>\n    }\n)\n"
                                "def \"Char\" (references = @rig.usda@</Rig>) {\n    over \"Anim\" {\n"
                                "        double x = 2\n    }\n}\n");
    auto stage = Stage::open(layer);
    EXPECT_EQ(childNames(*stage, "/Char"), (std::vector<std::string>{"Inner", "Anim"}));
    EXPECT_TRUE(childNames(*stage, "/Char/Inner").empty());
    EXPECT_EQ(stackOf(*stage, "/Char/Anim"),
              (std::vector<std::string>{"layer.usda /Char/Anim", "rig.usda /Rig/Inner/Anim"}));
    EXPECT_EQ(stage->find(SdfPath("/Char/Inner"))->prohibitedChildren, std::vector<std::string>{"Anim"});

    std::string prim = s.write("prim.usda",
                               "#usda 1.0\ndef \"Char\" (\n    references = @rig.usda@</Rig>\n"
                               "    relocates = { <Inner/Anim>: <Anim> }\n) {\n}\n");
    stage = Stage::open(prim);
    EXPECT_EQ(stackOf(*stage, "/Char/Anim"), std::vector<std::string>{"rig.usda /Rig/Inner/Anim"});
    stage = Stage::open(prim, [] {
        StageOptions o;
        o.usdMode = true;  // USD mode reads only layer-metadata relocates
        return o;
    }());
    EXPECT_EQ(childNames(*stage, "/Char/Inner"), std::vector<std::string>{"Anim"});
}

// Class opinions in the referencing layer apply across the reference (implied inherits).
TEST(usdCompositionArcs, ImpliedInheritsAcrossAReference) {
    Scene s;
    s.write("prop.usda",
            "#usda 1.0\ndef \"Prop\" (inherits = </_class_Prop>) {\n}\nclass \"_class_Prop\" {\n"
            "    double size = 1\n}\n");
    std::string set = s.write("set.usda",
                              "#usda 1.0\ndef \"Set\" {\n    def \"Prop\" (references = @prop.usda@</Prop>) {\n"
                              "    }\n}\nclass \"_class_Prop\" {\n    double size = 5\n}\n");
    auto stage = Stage::open(set);
    EXPECT_EQ(stackOf(*stage, "/Set/Prop"), (std::vector<std::string>{"set.usda /Set/Prop", "set.usda /_class_Prop",
                                                                      "prop.usda /Prop", "prop.usda /_class_Prop"}));
    double size = 0;
    stage->attribute(*stage->find(SdfPath("/Set/Prop")), "size")->asDouble(size);
    EXPECT_EQ(size, 5);
}

// Under an instance only what instances share composes: local overs below it are discarded.
TEST(usdCompositionArcs, InstancesDiscardLocalOpinionsBelowThem) {
    Scene s;
    s.write("proto.usda", "#usda 1.0\ndef \"Proto\" {\n    def \"Geo\" {\n        double r = 1\n    }\n}\n");
    std::string root = s.write("root.usda",
                               "#usda 1.0\ndef \"I\" (\n    instanceable = true\n"
                               "    references = @proto.usda@</Proto>\n) {\n    over \"Geo\" {\n"
                               "        double r = 9\n    }\n    def \"Local\" {\n    }\n}\n");
    auto stage = Stage::open(root);
    EXPECT_TRUE(stage->find(SdfPath("/I"))->instance);
    EXPECT_EQ(childNames(*stage, "/I"), std::vector<std::string>{"Geo"});
    EXPECT_EQ(stackOf(*stage, "/I/Geo"), std::vector<std::string>{"proto.usda /Proto/Geo"});
    StageOptions noInstancing;
    noInstancing.instancing = false;
    stage = Stage::open(root, noInstancing);
    EXPECT_EQ(childNames(*stage, "/I"), (std::vector<std::string>{"Geo", "Local"}));
}

// A selection authored inside a variant (or across an arc) is found when that variant is added.
TEST(usdCompositionArcs, VariantSelectionsFromAnywhereInTheIndex) {
    Scene s;
    s.write("model.usda",
            "#usda 1.0\ndef \"M\" (\n    variants = { string look = \"plain\" }\n"
            "    prepend variantSets = [\"look\", \"lod\"]\n) {\n    variantSet \"look\" = {\n"
            "        \"fancy\" (variants = { string lod = \"high\" }) {\n        }\n        \"plain\" {\n"
            "        }\n    }\n    variantSet \"lod\" = {\n        \"high\" {\n            def \"Hi\" {\n"
            "            }\n        }\n        \"low\" {\n        }\n    }\n}\n");
    std::string root = s.write("root.usda",
                               "#usda 1.0\ndef \"A\" (\n    references = @model.usda@</M>\n"
                               "    variants = { string look = \"fancy\" }\n) {\n}\n");
    auto stage = Stage::open(root);
    EXPECT_EQ(childNames(*stage, "/A"), std::vector<std::string>{"Hi"});  // the stronger selection wins
    StageOptions fallback;
    fallback.variantFallbacks = {{"lod", {"medium", "low"}}};
    stage = Stage::open(s.write("plain.usda", "#usda 1.0\ndef \"A\" (references = @model.usda@</M>) {\n}\n"), fallback);
    EXPECT_EQ(stackOf(*stage, "/A"), (std::vector<std::string>{"plain.usda /A", "model.usda /M",
                                                               "model.usda /M{look=plain}", "model.usda /M{lod=low}"}));
}

// A session layer is stronger than the root layer stack; expression variables choose layers.
TEST(usdCompositionArcs, SessionLayerAndExpressionVariables) {
    Scene s;
    s.write("a.usda", "#usda 1.0\ndef \"Asset\" {\n    double v = 1\n}\n");
    s.write("b.usda", "#usda 1.0\ndef \"Asset\" {\n    double v = 2\n}\n");
    std::string root = s.write("root.usda",
                               "#usda 1.0\n(\n    expressionVariables = { string WHICH = \"a\" }\n)\n"
                               "def \"X\" (references = @`\"./${WHICH}.usda\"`@</Asset>) {\n}\n");
    auto value = [](const Stage& st) {
        double v = 0;
        st.attribute(*st.find(SdfPath("/X")), "v")->asDouble(v);
        return v;
    };
    EXPECT_EQ(value(*Stage::open(root)), 1);
    StageOptions o;
    o.sessionLayer = s.write("session.usda", "#usda 1.0\n(\n    expressionVariables = { string WHICH = \"b\" }\n)\n");
    EXPECT_EQ(value(*Stage::open(root, o)), 2);
    o.sessionLayer = s.write("session2.usda", "#usda 1.0\nover \"X\" {\n    double v = 7\n}\n");
    auto stage = Stage::open(root, o);
    EXPECT_EQ(value(*stage), 7);
    EXPECT_EQ(stackOf(*stage, "/X"), (std::vector<std::string>{"session2.usda /X", "root.usda /X", "a.usda /Asset"}));
}

// reorder nameChildren in a stronger sublayer reorders children a weaker one defines
// (SdfApplyListOrdering: a child not named follows the named child before it).
TEST(usdCompositionArcs, ReorderStatementsAcrossSublayers) {
    Scene s;
    s.write("weak.usda",
            "#usda 1.0\ndef \"P\" {\n    def \"a\" {\n    }\n    def \"b\" {\n    }\n"
            "    def \"c\" {\n    }\n    double x\n    double y\n}\n");
    std::string root = s.write("root.usda",
                               "#usda 1.0\n(\n    subLayers = [@weak.usda@]\n)\nover \"P\" {\n"
                               "    reorder nameChildren = [\"c\", \"a\"]\n"
                               "    reorder properties = [\"y\", \"x\"]\n}\n");
    auto stage = Stage::open(root);
    EXPECT_EQ(childNames(*stage, "/P"), (std::vector<std::string>{"c", "a", "b"}));
    EXPECT_EQ(stage->find(SdfPath("/P"))->propertyNames, (std::vector<std::string>{"y", "x"}));
}

// "#sdf 1.4.32" layers and the .sdf extension read like usda.
TEST(usdCompositionArcs, SdfCookieAndExtension) {
    Scene s;
    s.write("old.sdf", "#sdf 1.4.32\ndef \"Old\" {\n    double v = 3\n}\n");
    std::string root = s.write("root.sdf", "#sdf 1.4.32\ndef \"R\" (references = @./old.sdf@</Old>) {\n}\n");
    auto stage = Stage::open(root);
    EXPECT_EQ(stackOf(*stage, "/R"), (std::vector<std::string>{"root.sdf /R", "old.sdf /Old"}));
}

// Recoverable composition errors drop the arc and name the layer, line and arc.
TEST(usdCompositionArcs, RecoverableErrorsAreLocatedWarnings) {
    Scene s;
    std::string root = s.write("root.usda",
                               "#usda 1.0\n(\n    subLayers = [@missing_sub.usda@, @root.usda@]\n)\n"
                               "def \"A\" (payload = @missing_payload.usda@</P>) {\n}\n"
                               "def \"B\" (references = </Nowhere>) {\n}\n"
                               "def \"C\" (inherits = </C/Child>) {\n    def \"Child\" {\n    }\n}\n");
    auto stage = Stage::open(root);
    EXPECT_TRUE(stage->find(SdfPath("/A")) && stage->find(SdfPath("/B")) && stage->find(SdfPath("/C/Child")));
    EXPECT_TRUE(anyWarning(*stage, root + ":3:18: could not open sublayer @missing_sub.usda@"))
        << stage->warnings().size();
    EXPECT_TRUE(anyWarning(*stage, root + ":3:38: sublayer cycle"));
    EXPECT_TRUE(anyWarning(*stage, root + ":5:20: could not open @missing_payload.usda@ for the payload of </A>"));
    EXPECT_TRUE(anyWarning(*stage, root + ":7:23: unresolved reference: </Nowhere>"));
    EXPECT_TRUE(anyWarning(*stage, root + ":9:10: composition cycle"));
}
