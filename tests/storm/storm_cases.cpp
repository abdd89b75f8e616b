// The Storm cases and their tolerances. Each case's tolerance is its agreement measured on
// lavapipe (kMeasured: worst channel's mean and 95th percentile of |ours - Storm|, 8-bit steps)
// plus a stated margin: mean x 1.05 + 0.1, p95 x 1.05 + 1 rounded up. lavapipe renders these
// scenes the same on every run (every figure below was measured again, to the digit, a session
// after it was set), so the margin is for a step of quantisation, and a change that moves a
// render away from Storm's by more fails here. README
// ("Agreement with Storm") lists the figures and what the remaining differences are.
#include <cmath>
#include <map>
#include <stdexcept>

#include "tests/storm/storm_harness.h"

namespace heliograph::storm {

namespace {
struct Measured {
    double mean, p95;
};

// Measured with the defaults (multiscatter shading), heliograph at the commit that set them, and
// again (the same figures) with issue 20's asset.usda and the uniform-dome fix.
const std::map<std::string, Measured> kMeasured = {
    {"basicSubdivTags", {16.47, 126}},
    {"basicSubdivTagsRefined", {8.53, 95}},
    {"domeGrid", {2.33, 10}},
    {"domeGridSpecWorkflow", {2.69, 14}},
    {"domeInvis", {3.89, 0}},
    {"domeMetallic", {0.38, 0}},
    {"domeMetallicSpecWorkflow", {0.49, 0}},
    {"domeRough", {0.37, 0}},
    {"domeYupBack", {8.89, 67}},
    {"domeYupFront", {8.88, 67}},
    {"domeZupBack", {9.39, 69}},
    {"domeZupFront", {8.84, 63}},
    {"materialXclearcoat", {3.09, 18}},
    {"materialXdefault", {1.34, 6}},
    {"materialXemissive", {2.17, 13}},
    {"materialXmetallic", {4.88, 12}},
    {"materialXnormalMap", {20.95, 165}},
    {"materialXopacity", {3.90, 27}},
    {"materialXworkflow", {2.58, 5}},
    {"nativeClearcoat", {4.00, 21}},
    {"nativeDefault", {1.34, 6}},
    {"nativeEmissive", {2.17, 13}},
    {"nativeMetallic", {4.88, 12}},
    {"nativeNormalMap", {0.84, 1}},
    {"nativeOpacity", {3.90, 27}},
    {"nativeWorkflow", {2.58, 5}},
    {"previewConnectedScalar", {1.14, 1}},
    {"previewFallback", {1.16, 1}},
    {"previewFallbackPrimvar", {0.06, 1}},
    {"previewFallbackTexture", {0.06, 1}},
    {"previewInstancedMaterial", {1.09, 1}},
    {"previewMaterialInterface", {2.00, 1}},
    {"previewNormalMap", {0.97, 5}},
    {"previewOpacityThreshold", {0.02, 0}},
    {"previewPrimvarFallback", {0.06, 1}},
    {"previewPrimvarReaderOpacity", {6.68, 54}},  // draw order: reversing the faces moves 1 % of pixels by <= 50
    {"previewPrimvars", {1.21, 1}},
    {"previewSourceColorSpace", {0.11, 1}},
    {"previewSpecular", {0.31, 0}},
    {"previewTexture", {0.17, 1}},
    {"previewTextureFallback", {0.06, 1}},
    {"previewTextureNoFile", {0.06, 1}},
    {"previewTextureOpacity", {0.19, 1}},
    {"previewTextureScaleAndBias", {0.14, 1}},
    {"previewTextureWithToken", {0.06, 1}},
    {"previewTransform2d", {0.27, 1}},
    {"previewTranslucent", {0.23, 1}},
};

void setTolerance(StormCase& c) {
    const auto it = kMeasured.find(c.name);
    if (it == kMeasured.end()) throw std::logic_error("no measured agreement for Storm case " + c.name);
    c.meanTolerance = it->second.mean * 1.05 + 0.1;
    c.p95Tolerance = std::ceil(it->second.p95 * 1.05 + 1.0);
}

StormCase mx(std::string name, std::string scene, std::string baseline, std::string twin = {}) {
    StormCase c;
    c.name = std::move(name);
    c.dir = "testUsdImagingGLMaterialXvsNative";
    c.scene = std::move(scene);
    c.baseline = std::move(baseline);
    c.camera = "/Camera";
    c.twin = std::move(twin);
    if (!c.baseline.empty()) setTolerance(c);
    return c;
}

StormCase dome(std::string name, std::string scene, std::string baseline, std::string camera) {
    StormCase c;
    c.name = std::move(name);
    c.dir = "testUsdImagingGLDomeLight";
    c.scene = std::move(scene);
    c.baseline = "testUsdImagingGLDomeLight_" + baseline + ".png";
    c.camera = std::move(camera);
    setTolerance(c);
    return c;
}

StormCase preview(std::string stem) {
    StormCase c;
    c.name = "preview" + stem;
    c.dir = "testUsdImagingGLPreviewSurface";
    c.scene = "testPreviewSurface" + stem + ".usda";
    c.baseline = "testPreviewSurface" + stem + ".png";
    c.sceneLights = false;
    c.complexity = "low";  // the PreviewSurface tests pass no -complexity
    setTolerance(c);
    return c;
}

StormCase subdivTags(std::string name, std::string baseline, std::string complexity) {
    StormCase c;
    c.name = std::move(name);
    c.dir = "testUsdImagingGLBasicDrawing";
    c.scene = "subdivTags.usda";
    c.baseline = std::move(baseline);
    c.sceneLights = false;
    c.complexity = std::move(complexity);
    setTolerance(c);
    return c;
}
}  // namespace

const std::vector<StormCase>& stormCases() {
    static const std::vector<StormCase> cases = [] {
        std::vector<StormCase> v;
        v.push_back(mx("nativeDefault", "nativeDefault.usda", "default.png"));
        v.push_back(mx("materialXdefault", "materialXdefault.usda", "default.png", "nativeDefault"));
        v.push_back(mx("nativeMetallic", "nativeMetallic.usda", "metallic.png"));
        v.push_back(mx("materialXmetallic", "materialXmetallic.usda", "metallic.png", "nativeMetallic"));
        v.push_back(mx("nativeWorkflow", "nativeWorkflow.usda", "workflow.png"));
        v.push_back(mx("materialXworkflow", "materialXworkflow.usda", "workflow.png", "nativeWorkflow"));
        v.push_back(mx("nativeOpacity", "nativeOpacity.usda", "opacity.png"));
        v.push_back(mx("materialXopacity", "materialXopacity.usda", "opacity.png", "nativeOpacity"));
        v.push_back(mx("nativeClearcoat", "nativeClearcoat.usda", "clearcoat.png"));
        // clearcoatMaterials.mtlx gives its last three materials clearcoatRoughness 1 where
        // nativeClearcoat (and so the baseline) has 0.01: the twin is the native scene so changed.
        v.push_back(mx("materialXclearcoat", "materialXclearcoat.usda", "clearcoat.png", "nativeClearcoatRough"));
        StormCase rough = mx("nativeClearcoatRough", "nativeClearcoat.usda", "");
        rough.edits = {{"float inputs:clearcoatRoughness = 0.01", "float inputs:clearcoatRoughness = 1.0"}};
        v.push_back(rough);
        v.push_back(mx("nativeEmissive", "nativeEmissive.usda", "emissive.png"));
        v.push_back(mx("materialXemissive", "materialXemissive.usda", "emissive.png", "nativeEmissive"));
        v.push_back(mx("nativeNormalMap", "nativeNormalMap.usda", "normalMapped.png"));
        // materialXnormalMap's document authors diffuseColor 1 where nativeNormalMap (and so the
        // baseline) has 0.2: its twin is the native scene with that one value changed.
        v.push_back(mx("materialXnormalMap", "materialXnormalMap.usda", "normalMapped.png", "nativeNormalMapWhite"));
        StormCase white = mx("nativeNormalMapWhite", "nativeNormalMap.usda", "");
        white.edits = {{"color3f inputs:diffuseColor = (0.2, 0.2, 0.2)", "color3f inputs:diffuseColor = (1, 1, 1)"}};
        v.push_back(white);

        v.push_back(dome("domeZupFront", "domeLightZup.usda", "ZupFront", "/Scene/FrontCamera"));
        v.push_back(dome("domeZupBack", "domeLightZup.usda", "ZupBack", "/Scene/BackCamera"));
        v.push_back(dome("domeYupFront", "domeLightYup.usda", "YupFront", "/Scene/FrontCamera"));
        v.push_back(dome("domeYupBack", "domeLightYup.usda", "YupBack", "/Scene/BackCamera"));
        v.push_back(dome("domeMetallic", "sphereMetallic.usda", "metallic", ""));
        v.push_back(dome("domeMetallicSpecWorkflow", "sphereMetallic_specwf.usda", "metallic_specwf", ""));
        v.push_back(dome("domeRough", "sphereRough.usda", "rough", ""));
        v.push_back(dome("domeGrid", "sphereGrid.usda", "grid", ""));
        v.push_back(dome("domeGridSpecWorkflow", "sphereGrid_specwf.usda", "grid_specwf", ""));
        // invisDome.usda lights with UVtemplate_1x1.tex, which is not in shared/ (a .tex is
        // RenderMan's, not a format we read): the scene renders with a warning, and its dome is
        // invisible, so nothing lights the sphere (-frameAll, as OpenUSD's test).
        v.push_back(dome("domeInvis", "invisDome.usda", "invis", ""));
        // Left out: multiDomeLights.usda (its first dome's .tex is missing: lit by that dome's
        // colour, with a warning; its sphere was black, a white dome taken for "no colour" and
        // left at the 0.03 default ambient: uniform_dome_test) is lit by Storm through its second
        // dome, which shows the missing texture as red, where we light by one dome, the first.

        for (const char* stem : {"ConnectedScalar",   "Fallback",
                                 "FallbackPrimvar",   "FallbackTexture",
                                 "InstancedMaterial", "MaterialInterface",
                                 "NormalMap",         "OpacityThreshold",
                                 "PrimvarFallback",   "PrimvarReaderOpacity",
                                 "Primvars",          "SourceColorSpace",
                                 "Specular",          "Texture",
                                 "TextureFallback",   "TextureNoFile",
                                 "TextureOpacity",    "TextureScaleAndBias",
                                 "TextureWithToken",  "Transform2d",
                                 "Translucent"})
            v.push_back(preview(stem));
        // Displacement (-complexity 1.4) displaces: we do not. Animated is four time samples.
        v.push_back(subdivTags("basicSubdivTags", "testUsdImagingGLBasicDrawing_subdivTags.png", "low"));
        // -complexity 1.4: beyond our finest level.
        v.push_back(
            subdivTags("basicSubdivTagsRefined", "testUsdImagingGLBasicDrawing_subdivTagsRefined.png", "veryhigh"));
        return v;
    }();
    return cases;
}

}  // namespace heliograph::storm
