#include "formats/colour/colour_space.h"

#include <algorithm>
#include <array>
#include <cctype>

namespace heliograph::colour {
namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

bool among(const std::string& name, std::initializer_list<const char*> names) {
    const std::string n = lower(name);
    return std::any_of(names.begin(), names.end(), [&](const char* k) { return n == lower(k); });
}

}  // namespace

bool isLinearRec709(const std::string& name) {
    // MaterialX, the OCIO ACES configs (cg-config, studio-config, 1.2), OpenUSD's names.
    return among(name, {"lin_rec709", "lin_srgb", "Linear Rec.709 (sRGB)", "Utility - Linear - sRGB",
                        "Linear - sRGB", "scene-linear Rec.709-sRGB", "lin_rec709_scene", "linear"});
}

std::optional<TexelDecode> texelDecode(const std::string& declared) {
    if (declared.empty() || among(declared, {"auto"})) return std::nullopt;
    if (among(declared, {"sRGB", "srgb_texture", "sRGB - Texture", "Utility - sRGB - Texture", "srgb_rec709_scene"}))
        return TexelDecode::Srgb;
    if (among(declared, {"raw", "data", "Utility - Raw", "none"}) || isLinearRec709(declared)) return TexelDecode::AsIs;
    return TexelDecode::Convert;
}

}  // namespace heliograph::colour
