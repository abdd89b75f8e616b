#include "formats/colour/display_transform.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "formats/colour/colour_loader.h"
#include "pipeline/core/error.h"
#include "pipeline/core/hash.h"

namespace heliograph::colour {
namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
}

DisplayTransform builtinDisplay(const DisplayRequest& r) {
    DisplayTransform t;
    if (!r.display.empty() && lower(r.display) != "srgb")
        throw InputError("--display", "the built-in config has one display, sRGB, not '" + r.display + "'");
    BuiltinView v = BuiltinView::Neutral;
    if (!r.view.empty() && !parseBuiltinView(r.view, v))
        throw InputError("--view", "the built-in config's sRGB display has the views Neutral, ACES fitted and Raw, not '" +
                                       r.view + "'");
    t.view = builtinViewName(v);
    t.key = "builtin|sRGB|" + t.view;
    return t;
}

}  // namespace

bool parseBuiltinView(const std::string& name, BuiltinView& out) {
    const std::string n = lower(name);
    if (n == "neutral") return out = BuiltinView::Neutral, true;
    if (n == "aces fitted" || n == "aces") return out = BuiltinView::AcesFitted, true;
    if (n == "raw" || n == "none") return out = BuiltinView::Raw, true;
    return false;
}

std::string builtinViewName(BuiltinView v) {
    return v == BuiltinView::AcesFitted ? "ACES fitted" : v == BuiltinView::Raw ? "Raw" : "Neutral";
}

DisplayTransform resolveDisplay(const DisplayRequest& r, const char* ocioEnv) {
    std::string file = r.ocio;
    const char* origin = "--ocio";
    if (file.empty() && ocioEnv && *ocioEnv) file = ocioEnv, origin = "$OCIO";
    if (file.empty() || file == "builtin") return builtinDisplay(r);
    if (!fs::is_regular_file(file)) throw InputError(file, fmt::format("{}: no such OCIO config", origin));
    DisplayTransform t;
    t.config = fs::absolute(file).lexically_normal();
    ConfigInfo info = describeConfig(t.config);
    t.display = r.display.empty() ? info.defaultDisplay : r.display;
    auto d = std::find_if(info.displays.begin(), info.displays.end(), [&](const auto& e) { return e.first == t.display; });
    if (d == info.displays.end()) {
        std::vector<std::string> names;
        for (const auto& e : info.displays) names.push_back(e.first);
        throw InputError(t.config.string(), fmt::format("no display '{}' (it has {})", t.display, joined(names)));
    }
    // A display's first view is its default (OCIO's rule), the config's default view for its default display.
    t.view = !r.view.empty() ? r.view : t.display == info.defaultDisplay ? info.defaultView
                                    : d->second.empty()                  ? std::string()
                                                                         : d->second.front();
    if (std::find(d->second.begin(), d->second.end(), t.view) == d->second.end())
        throw InputError(t.config.string(),
                         fmt::format("display '{}' has no view '{}' (it has {})", t.display, t.view, joined(d->second)));
    t.key = fmt::format("{}|{}|{}|{}", hashFile(t.config), t.display, t.view, displayCacheId(t.config, t.display, t.view));
    return t;
}

std::vector<std::uint8_t> encodeDisplay(const float* src, std::size_t pixels, float exposureEv,
                                        const DisplayTransform& t) {
    const float scale = std::exp2(exposureEv);
    std::vector<float> rgba(src, src + 4 * pixels);
    for (std::size_t i = 0; i < pixels; ++i) {
        float* p = &rgba[4 * i];
        const float a = std::clamp(p[3], 0.0f, 1.0f);
        const float k = (a > 0.0f && a < 1.0f ? 1.0f / a : 1.0f) * scale;  // premultiplied -> straight
        for (int c = 0; c < 3; ++c) p[c] *= k;
        p[3] = a;
    }
    toDisplay(t.config, t.display, t.view, rgba.data(), pixels);
    std::vector<std::uint8_t> out(4 * pixels);
    for (std::size_t i = 0; i < 4 * pixels; ++i) {
        const float v = rgba[i];
        out[i] = std::uint8_t(std::lround(std::clamp(std::isnan(v) ? 0.0f : v, 0.0f, 1.0f) * 255.0f));
    }
    return out;
}

}  // namespace heliograph::colour
