// Every layer (text or crate) and package under shared/assets/usd imports, except the documented
// failures.
#include "formats/usd/import.h"
#include "formats/usd/stage.h"
#include "pipeline/core/error.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>

#include <set>

using namespace heliograph;
using namespace heliograph::usd;
namespace fs = std::filesystem;

namespace {
// Layers authored to test missing-file handling: the arc to the missing file is dropped with a
// warning that names it (as Pcp reports it), and the rest composes.
const std::map<std::string, std::string>& expectedWarnings() {
    static const std::map<std::string, std::string> warnings = {
        {"usd-wg/test_assets/foundation/stage_composition/payload/payload_invalid.usda", "file_does_not_exist.usda"},
        {"usd-wg/test_assets/foundation/stage_composition/references/reference_invalid.usda", "file_does_not_exist.usda"},
        {"usd-wg/test_assets/foundation/stage_composition/references_prim/reference_prim_in_other_file.usda",
         "file_does_not_exist.usda"},
        {"usd-wg/test_assets/foundation/stage_composition/subLayer/sublayer_invalid.usda", "file_does_not_exist.usda"},
        // OpenUSD's crate test layers, copied flat without the layers beside them that they
        // reference (usd_crate_test puts them back in their folders, where they import): each
        // composes without the missing layer, warning at the arc that names it.
        {"crate/openusd/usd__bin__usdchecker__testUsdChecker__bad__refAbc.usdc", "@./alembic.abc@"},
        {"crate/openusd/usd__bin__usdchecker__testUsdChecker__clean__clean.usdc", "@./geom.usdc@"},
        {"crate/openusd/usd__usd__testUsdCratePayloadConversionFromVersion07.testenv__crate07SinglePayload.usdc",
         "@Payload.usda@"},
        {"crate/openusd/usd__usd__testUsdCrateRelocates.testenv__root_no_relocates.usdc", "@model.usdc@"},
        {"crate/openusd/usd__usd__testUsdCrateRelocates.testenv__root_with_relocates.usdc", "@model.usdc@"},
        {"crate/openusd/usd__usdUtils__testUsdUtilsDependencies__computeAllDependencies__crate.usdc", "@./sub_a.usd@"},
        {"crate/openusd/usd__usdUtils__testUsdUtilsDependencyExtractor__crate.usdc", "@./sub_a.usd@"},
    };
    return warnings;
}

// Layers that must fail, and why. Each reason is checked against the error text.
const std::map<std::string, std::string>& expectedFailures() {
    static const std::map<std::string, std::string> failures = {
        // Corrupt on purpose (OpenUSD's testUsdReadOutOfBounds): refused before anything is read
        // past its end.
        {"crate/openusd/usd__usd__testUsdReadOutOfBounds__corrupt.usd",
         "corrupt binary USD (crate) file: TOKENS (61000 bytes at byte 128) runs past the end of the file (606 bytes)"},
    };
    return failures;
}

const scene::Mesh* meshNamed(const scene::Scene& s, const std::string& name) {
    for (auto& m : s.meshes)
        if (m.name == name) return &m;
    return nullptr;
}
}  // namespace

TEST(usdSharedAssets, EveryTextLayerImports) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    fs::path root = assets / "usd";
    if (!fs::is_directory(root)) GTEST_SKIP() << "no shared/assets/usd";
    int imported = 0, failedAsExpected = 0, warnedAsExpected = 0;
    // The collections reference shared layers in parent folders (usd-wg's _common): the asset root
    // is the whole collection, not each layer's directory.
    StageOptions options;
    options.assetRoots = {root.string()};
    for (auto& entry : fs::recursive_directory_iterator(root)) {
        if (!entry.is_regular_file()) continue;
        // Text or crate is decided by the first bytes, not the extension; .usdc is always crate.
        std::string ext = entry.path().extension().string();
        if (ext != ".usda" && ext != ".usdz" && ext != ".usd" && ext != ".usdc") continue;
        std::string rel = fs::relative(entry.path(), root).generic_string();
        auto expected = expectedFailures().find(rel);
        try {
            scene::Scene s = importUsd(entry.path(), options);
            EXPECT_EQ(expected, expectedFailures().end()) << rel << " was expected to fail";
            if (auto w = expectedWarnings().find(rel); w != expectedWarnings().end()) {
                bool named = std::any_of(s.warnings.begin(), s.warnings.end(),
                                         [&](const std::string& x) { return x.find(w->second) != std::string::npos; });
                EXPECT_TRUE(named) << rel << " composed without a warning naming " << w->second;
                ++warnedAsExpected;
            }
            ++imported;
        } catch (const InputError& e) {
            // A located, one-line reason (the CLI prints it as the whole error).
            EXPECT_FALSE(e.where().file.empty()) << rel << ": " << e.what();
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << rel << ": " << e.what();
            if (expected == expectedFailures().end()) {
                ADD_FAILURE() << rel << ": " << e.what();
            } else {
                EXPECT_NE(std::string(e.what()).find(expected->second), std::string::npos) << e.what();
                ++failedAsExpected;
            }
        }
    }
    EXPECT_GT(imported, 100);
    EXPECT_EQ(failedAsExpected, static_cast<int>(expectedFailures().size()));
    EXPECT_EQ(warnedAsExpected, static_cast<int>(expectedWarnings().size()));
}

// tinyusdz's crate samples (written by OpenUSD) import: each is a cube.
TEST(usdSharedAssets, TinyusdzCrateLayersImport) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    for (const char* name : {"texturedcube.usdc", "translated-cube.usdc", "cube-previewsurface.usdc", "cube.usdz"}) {
        fs::path file = assets / "usd" / "tinyusdz" / name;
        if (!fs::exists(file)) continue;
        scene::Scene s = importUsd(file);
        ASSERT_EQ(s.meshes.size(), 1u) << name;
        EXPECT_EQ(s.meshes[0].faceVertexCounts.size(), 6u) << name;
        EXPECT_EQ(s.meshes[0].points.size(), 8u) << name;
    }
}

// usd-wg SubdivisionSurfaces: the `creases` variant set lives inside the `quad_creases` variant of
// `geo`, in a layer reached through reference → payload → reference → internal reference.
TEST(usdSharedAssets, SpinningPyramidsCreaseVariants) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    fs::path file = assets / "usd" / "usd-wg" / "full_assets" / "SubdivisionSurfaces" / "Creases_SpinningPyramids.usda";
    if (!fs::exists(file)) GTEST_SKIP() << "no SubdivisionSurfaces asset";
    scene::Scene s = importUsd(file);
    ASSERT_EQ(s.meshes.size(), 3u);
    ASSERT_EQ(s.cameras.size(), 1u);
    EXPECT_EQ(s.metersPerUnit, 1.0);
    const scene::Mesh* none = meshNamed(s, "/World/Pyramid_NoCreases/geo/shape");
    const scene::Mesh* edges = meshNamed(s, "/World/Pyramid_EdgeCreases/geo/shape");
    const scene::Mesh* corners = meshNamed(s, "/World/Pyramid_CornerCreases/geo/shape");
    ASSERT_TRUE(none && edges && corners);
    for (const scene::Mesh* m : {none, edges, corners}) {
        EXPECT_EQ(m->faceVertexCounts.size(), 24u);
        EXPECT_EQ(m->faceVertexIndices.size(), 96u);
        EXPECT_EQ(m->points.size(), 20u);
        EXPECT_EQ(m->subdivision.scheme, scene::SubdivisionScheme::CatmullClark);
        EXPECT_EQ(m->normals.interpolation, scene::Interpolation::FaceVarying);
        EXPECT_EQ(m->st.values.size(), 96u);
        EXPECT_GE(m->material, 0);  // bound inside the mtl variant of the referenced layer
    }
    EXPECT_TRUE(none->subdivision.creaseIndices.empty());
    EXPECT_TRUE(none->subdivision.cornerIndices.empty());
    EXPECT_EQ(edges->subdivision.creaseIndices.size(), 12u);
    EXPECT_EQ(edges->subdivision.creaseLengths, std::vector<int>(6, 2));
    EXPECT_EQ(edges->subdivision.creaseSharpnesses, std::vector<float>(6, 100.0f));
    EXPECT_TRUE(edges->subdivision.cornerIndices.empty());
    EXPECT_EQ(corners->subdivision.cornerIndices, (std::vector<int>{0, 2}));
    EXPECT_EQ(corners->subdivision.cornerSharpnesses, (std::vector<float>{25, 25}));
    EXPECT_TRUE(corners->subdivision.creaseIndices.empty());
    const scene::Material& mat = s.materials.at(none->material);
    EXPECT_EQ(mat.name, "/World/Pyramid_NoCreases/mtl/PyramidMaterial");
    EXPECT_FLOAT_EQ(mat.roughnessFactor, 0.1625f);

    // The --variant override reaches the nested set in every instance.
    StageOptions options;
    options.variantSelections["creases"] = "corners";
    scene::Scene all = importUsd(file, options);
    for (auto& m : all.meshes) EXPECT_EQ(m.subdivision.cornerIndices.size(), 2u) << m.name;
    options.variantSelections = {{"geo", "quad_holes"}};
    scene::Scene holes = importUsd(file, options);
    ASSERT_EQ(holes.meshes.size(), 3u);
    EXPECT_EQ(holes.meshes[0].faceVertexCounts.size(), 16u);
    EXPECT_EQ(holes.meshes[0].subdivision.holeIndices, (std::vector<int>{0, 1, 2, 3}));
}

TEST(usdSharedAssets, OpenUsdSubdivTags) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    fs::path file = assets / "usd" / "openusd" / "testUsdImagingGLBasicDrawing" / "subdivTags.usda";
    if (!fs::exists(file)) GTEST_SKIP() << "no subdivTags.usda";
    scene::Scene s = importUsd(file);
    EXPECT_EQ(s.meshes.size(), 6u);
    std::size_t withCreases = 0, withCorners = 0, withHoles = 0;
    for (auto& m : s.meshes) {
        withCreases += !m.subdivision.creaseIndices.empty();
        withCorners += !m.subdivision.cornerIndices.empty();
        withHoles += !m.subdivision.holeIndices.empty();
    }
    EXPECT_EQ(withCreases, 1u);
    EXPECT_EQ(withCorners, 1u);
    EXPECT_EQ(withHoles, 0u);
    const scene::Mesh* cube2 = meshNamed(s, "/Geom/xform2/cube2");
    const scene::Mesh* plane1 = meshNamed(s, "/Geom/xform4/plane1");
    const scene::Mesh* plane3 = meshNamed(s, "/Geom/xform6/plane3");
    ASSERT_TRUE(cube2 && plane1 && plane3);
    EXPECT_EQ(cube2->faceVertexCounts.size(), 6u);
    EXPECT_EQ(cube2->subdivision.creaseIndices.size(), 8u);
    EXPECT_EQ(plane1->faceVertexCounts.size(), 9u);
    EXPECT_EQ(plane1->subdivision.interpolateBoundary, "edgeOnly");
    EXPECT_EQ(plane3->subdivision.interpolateBoundary, "none");
}
