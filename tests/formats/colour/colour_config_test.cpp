// OpenColorIO through the loader the binary uses (the colour module is dlopen'ed): the built-in
// config's conversions against fp64 references from the colour spaces' definitions
// (colour_reference.h), a config file's displays against their closed forms, and how --ocio,
// $OCIO, --display and --view are resolved.
#include <gtest/gtest.h>

#include <fstream>

#include "formats/colour/colour_loader.h"
#include "formats/colour/colour_space.h"
#include "formats/colour/display_transform.h"
#include "pipeline/core/error.h"
#include "tests/formats/colour/colour_reference.h"
#include "tests/support/test_paths.h"

namespace heliograph::colour {
namespace {
namespace fs = std::filesystem;

const fs::path kTestConfig = test::testData() / "ocio" / "test_config.ocio";

// Colours spanning the gamut and beyond it (negative, above 1).
std::vector<glm::dvec3> probes() {
    return {{0, 0, 0}, {1, 1, 1}, {0.18, 0.18, 0.18}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.8, 0.3, 0.05}, {4, 2, 0.5}, {0.02, 0.5, 0.9}};
}

void expectConverts(const std::string& space, const glm::dmat3& reference, double tolerance) {
    std::vector<float> rgba;
    for (auto c : probes()) rgba.insert(rgba.end(), {float(c.r), float(c.g), float(c.b), 0.25f});
    toRenderingSpace({}, space, rgba.data(), rgba.size() / 4);
    for (std::size_t i = 0; i < probes().size(); ++i) {
        glm::dvec3 want = reference * probes()[i];
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(rgba[4 * i + k], want[k], tolerance * std::max(1.0, std::fabs(want[k])))
                << space << " probe " << i << " channel " << k;
        EXPECT_EQ(rgba[4 * i + 3], 0.25f) << "alpha is not converted";
    }
}

TEST(BuiltinConfig, AcesCgIsAp1AdaptedToD65ByBradford) { expectConverts("acescg", test::ap1ToRec709(), 2e-5); }

TEST(BuiltinConfig, Aces2065IsAp0AdaptedToD65ByBradford) { expectConverts("ACES2065-1", test::ap0ToRec709(), 2e-5); }

TEST(BuiltinConfig, AliasesAndCaseNameTheSameSpaces) {
    expectConverts("lin_ap1", test::ap1ToRec709(), 2e-5);
    expectConverts("ACEScg", test::ap1ToRec709(), 2e-5);
    expectConverts("Linear Rec.709 (sRGB)", glm::dmat3(1.0), 1e-7);
}

TEST(BuiltinConfig, SrgbTextureIsTheIecCurve) {
    std::vector<float> rgba;
    for (int k = 0; k < 256; ++k) rgba.insert(rgba.end(), {k / 255.0f, k / 255.0f, k / 255.0f, 1.0f});
    toRenderingSpace({}, "srgb_texture", rgba.data(), 256);
    for (int k = 0; k < 256; ++k) EXPECT_NEAR(rgba[4 * k], test::srgbDecode(k / 255.0), 2e-5) << k;
}

TEST(BuiltinConfig, GammaTexturesArePurePowers) {
    std::vector<float> rgba = {0.5f, 0.25f, 1.0f, 1.0f};
    toRenderingSpace({}, "g22_rec709", rgba.data(), 1);
    EXPECT_NEAR(rgba[0], std::pow(0.5, 2.2), 1e-5);
    EXPECT_NEAR(rgba[1], std::pow(0.25, 2.2), 1e-5);
    EXPECT_NEAR(rgba[2], 1.0, 1e-6);
}

TEST(BuiltinConfig, DescribesItsDisplayAndRenderingSpace) {
    ConfigInfo info = describeConfig({});
    EXPECT_EQ(info.renderingSpace, "lin_rec709");
    EXPECT_EQ(info.defaultDisplay, "sRGB");
    ASSERT_EQ(info.displays.size(), 1u);
    for (const char* cs : {"lin_rec709", "srgb_texture", "acescg", "aces2065-1", "raw", "g22_rec709"})
        EXPECT_NE(std::find(info.colorSpaces.begin(), info.colorSpaces.end(), cs), info.colorSpaces.end()) << cs;
}

TEST(BuiltinConfig, AnUnknownColourSpaceIsAnError) {
    float rgba[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    EXPECT_THROW(toRenderingSpace({}, "no_such_space", rgba, 1), std::runtime_error);
}

TEST(TexelDecode, SrgbRawAndLinearNeedNoOpenColorIo) {
    EXPECT_EQ(texelDecode("sRGB"), TexelDecode::Srgb);
    EXPECT_EQ(texelDecode("srgb_texture"), TexelDecode::Srgb);
    EXPECT_EQ(texelDecode("raw"), TexelDecode::AsIs);
    EXPECT_EQ(texelDecode("lin_rec709"), TexelDecode::AsIs);
    EXPECT_EQ(texelDecode("Linear Rec.709 (sRGB)"), TexelDecode::AsIs);
    EXPECT_EQ(texelDecode("acescg"), TexelDecode::Convert);
    EXPECT_EQ(texelDecode("g22_rec709"), TexelDecode::Convert);
    EXPECT_FALSE(texelDecode("auto").has_value());
    EXPECT_FALSE(texelDecode("").has_value());
}

TEST(ConfigFile, DisplaysAndViewsAreTheFilesAndDefaultsComeFromIt) {
    ConfigInfo info = describeConfig(kTestConfig);
    EXPECT_EQ(info.renderingSpace, "Linear Rec.709 (sRGB)");
    EXPECT_EQ(info.defaultDisplay, "Gamma 2.2");
    EXPECT_EQ(info.defaultView, "Display");
    DisplayTransform t = resolveDisplay({kTestConfig.string(), "", ""}, nullptr);
    EXPECT_EQ(t.display, "Gamma 2.2");
    EXPECT_EQ(t.view, "Display");
    EXPECT_FALSE(t.builtin());
    DisplayTransform lin = resolveDisplay({kTestConfig.string(), "Linear", ""}, nullptr);
    EXPECT_EQ(lin.view, "Raw");
    EXPECT_NE(lin.key, t.key);
}

TEST(ConfigFile, DisplayViewHasItsClosedForm) {
    for (const char* view : {"Display", "Half exposure"}) {
        DisplayTransform t = resolveDisplay({kTestConfig.string(), "Gamma 2.2", view}, nullptr);
        const double k = std::string(view) == "Display" ? 1.0 : 0.5;
        // Premultiplied input with alpha 0.5 and exposure +1 EV: straight colour c / a * 2.
        std::vector<float> px;
        std::vector<double> c = {0.0, 0.01, 0.05, 0.1, 0.2, 0.3, 0.45, 0.5, 2.0};
        for (double v : c) px.insert(px.end(), {float(v * 0.5), float(v * 0.25), float(v * 0.125), 0.5f});
        auto out = encodeDisplay(px.data(), c.size(), 1.0f, t);
        for (std::size_t i = 0; i < c.size(); ++i) {
            const double straight[3] = {c[i] * 2.0, c[i], c[i] * 0.5};
            for (int ch = 0; ch < 3; ++ch) {
                const double want = std::lround(std::clamp(std::pow(k * straight[ch], 1 / 2.2), 0.0, 1.0) * 255.0);
                EXPECT_NEAR(out[4 * i + ch], want, 1.0) << view << " value " << c[i] << " channel " << ch;
            }
            EXPECT_EQ(out[4 * i + 3], 128);  // straight alpha 0.5
        }
    }
}

TEST(ConfigFile, AColourSpaceOfTheFileConvertsTextures) {
    std::vector<float> rgba = {0.8f, 0.3f, 0.05f, 1.0f};
    toRenderingSpace(kTestConfig, "acescg", rgba.data(), 1);
    glm::dvec3 want = test::ap1ToRec709() * glm::dvec3(0.8, 0.3, 0.05);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(rgba[k], want[k], 2e-5);
}

TEST(ResolveDisplay, BuiltinUnlessOcioOrItsVariableNamesAConfig) {
    DisplayTransform d = resolveDisplay({}, nullptr);
    EXPECT_TRUE(d.builtin());
    EXPECT_EQ(d.display, "sRGB");
    EXPECT_EQ(d.view, "Neutral");
    EXPECT_TRUE(resolveDisplay({}, "").builtin()) << "an empty $OCIO is unset";
    EXPECT_FALSE(resolveDisplay({}, kTestConfig.c_str()).builtin()) << "$OCIO names the config";
    EXPECT_TRUE(resolveDisplay({"builtin", "", ""}, kTestConfig.c_str()).builtin()) << "--ocio builtin wins";
    EXPECT_EQ(resolveDisplay({"", "sRGB", "aces fitted"}, nullptr).view, "ACES fitted");
    EXPECT_EQ(resolveDisplay({"", "", "none"}, nullptr).view, "Raw");
}

TEST(ResolveDisplay, UnknownDisplaysAndViewsNameTheFlagOrTheConfig) {
    try {
        resolveDisplay({"", "", "Filmic"}, nullptr);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().file, "--view");
    }
    try {
        resolveDisplay({kTestConfig.string(), "Gamma 2.2", "Filmic"}, nullptr);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(fs::path(e.where().file), kTestConfig);
        EXPECT_NE(e.message().find("Half exposure"), std::string::npos) << e.message();
    }
    EXPECT_THROW(resolveDisplay({(test::scratchDir() / "missing.ocio").string(), "", ""}, nullptr), InputError);
    const fs::path broken = test::scratchDir() / "broken.ocio";
    std::ofstream(broken) << "ocio_profile_version: 2.1\ncolorspaces: [\n";
    EXPECT_THROW(resolveDisplay({broken.string(), "", ""}, nullptr), InputError);
}

}  // namespace
}  // namespace heliograph::colour
