#include "formats/colour/builtin_config.h"

#include <initializer_list>

namespace heliograph::colour::detail {
namespace {

OCIO::TransformRcPtr builtin(const char* style, OCIO::TransformDirection dir = OCIO::TRANSFORM_DIR_FORWARD) {
    auto t = OCIO::BuiltinTransform::Create();
    t->setStyle(style);
    t->setDirection(dir);
    return t;
}

// sRGB's piecewise curve: forward decodes (pow((x + 0.055) / 1.055, 2.4) with its linear toe).
OCIO::TransformRcPtr srgbCurve(OCIO::TransformDirection dir) {
    auto t = OCIO::ExponentWithLinearTransform::Create();
    const double gamma[4] = {2.4, 2.4, 2.4, 1.0};
    const double offset[4] = {0.055, 0.055, 0.055, 0.0};
    t->setGamma(gamma);
    t->setOffset(offset);
    t->setDirection(dir);
    return t;
}

OCIO::TransformRcPtr power(double g) {
    auto t = OCIO::ExponentTransform::Create();
    const double v[4] = {g, g, g, 1.0};
    t->setValue(v);
    t->setNegativeStyle(OCIO::NEGATIVE_PASS_THRU);
    return t;
}

void add(OCIO::ConfigRcPtr& c, const char* name, const char* family, const char* description,
         std::initializer_list<const char*> aliases, OCIO::ConstTransformRcPtr toReference, bool data = false,
         OCIO::ConstTransformRcPtr fromReference = nullptr) {
    auto cs = OCIO::ColorSpace::Create(OCIO::REFERENCE_SPACE_SCENE);
    cs->setName(name);
    cs->setFamily(family);
    cs->setDescription(description);
    cs->setIsData(data);
    for (const char* a : aliases) cs->addAlias(a);
    if (toReference) cs->setTransform(toReference, OCIO::COLORSPACE_DIR_TO_REFERENCE);
    if (fromReference) cs->setTransform(fromReference, OCIO::COLORSPACE_DIR_FROM_REFERENCE);
    c->addColorSpace(cs);
}

OCIO::ConstConfigRcPtr make() {
    OCIO::ConfigRcPtr c = OCIO::Config::Create();
    c->setMajorVersion(2);
    c->setMinorVersion(1);
    c->setName("heliograph-builtin");
    c->setDescription("Heliograph's built-in config: linear Rec.709 rendering, sRGB / ACEScg textures, sRGB display");
    add(c, "lin_rec709", "Scene-linear", "Linear Rec.709 primaries, D65: the rendering space (the reference)",
        {"Linear Rec.709 (sRGB)", "lin_srgb", "scene-linear Rec.709-sRGB"}, nullptr);
    add(c, "srgb_texture", "Texture", "sRGB-encoded Rec.709 (IEC 61966-2-1)", {"sRGB - Texture", "sRGB"},
        srgbCurve(OCIO::TRANSFORM_DIR_FORWARD));
    add(c, "g22_rec709", "Texture", "Rec.709 primaries, pure 2.2 gamma", {"Gamma 2.2 Rec.709 - Texture"}, power(2.2));
    add(c, "g18_rec709", "Texture", "Rec.709 primaries, pure 1.8 gamma", {"Gamma 1.8 Rec.709 - Texture"}, power(1.8));
    add(c, "acescg", "ACES", "Linear AP1 primaries, ACES white (ACEScg)", {"ACEScg", "lin_ap1", "ACES - ACEScg"},
        builtin("UTILITY - ACES-AP1_to_LINEAR-REC709_BFD"));
    auto ap0 = OCIO::GroupTransform::Create();
    ap0->appendTransform(builtin("ACEScg_to_ACES2065-1", OCIO::TRANSFORM_DIR_INVERSE));
    ap0->appendTransform(builtin("UTILITY - ACES-AP1_to_LINEAR-REC709_BFD"));
    add(c, "aces2065-1", "ACES", "Linear AP0 primaries, ACES white (ACES2065-1)",
        {"ACES2065-1", "lin_ap0", "ACES - ACES2065-1"}, ap0);
    add(c, "raw", "Utility", "Data (normals, roughness, masks): never converted", {"Raw", "Utility - Raw"}, nullptr,
        true);
    add(c, "srgb_display", "Display", "The sRGB display encoding of linear Rec.709", {"sRGB - Display"}, nullptr,
        false, srgbCurve(OCIO::TRANSFORM_DIR_INVERSE));
    c->setRole(OCIO::ROLE_SCENE_LINEAR, "lin_rec709");
    c->setRole(OCIO::ROLE_RENDERING, "lin_rec709");
    c->setRole(OCIO::ROLE_REFERENCE, "lin_rec709");
    c->setRole(OCIO::ROLE_DEFAULT, "lin_rec709");
    c->setRole(OCIO::ROLE_DATA, "raw");
    c->setRole(OCIO::ROLE_COLOR_PICKING, "srgb_texture");
    c->setRole(OCIO::ROLE_TEXTURE_PAINT, "srgb_texture");
    c->addDisplayView("sRGB", "Raw", "srgb_display", "");
    c->setActiveDisplays("sRGB");
    c->setActiveViews("Raw");
    c->validate();
    return c;
}

}  // namespace

OCIO::ConstConfigRcPtr builtinConfig() {
    static const OCIO::ConstConfigRcPtr config = make();
    return config;
}

}  // namespace heliograph::colour::detail
