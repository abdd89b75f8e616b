#include "pipeline/turntable/turntable_config.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <cmath>
#include <regex>

#include "pipeline/core/error.h"
#include "stages/bake/sky_params.h"
#include "stages/subdivide/refine.h"

#include <cstdlib>

namespace heliograph::turntable {
namespace fs = std::filesystem;
using nlohmann::json;

void checkFrames(std::uint32_t frames, const std::string& where) {
    if (frames < 1 || frames > 100000) throw InputError(where, fmt::format("must be in 1..100000, not {}", frames));
}

void checkCubeSize(std::uint32_t size, const std::string& where) {
    if (size < 8 || size > 16384 || (size & (size - 1)))
        throw InputError(where, fmt::format("must be a power of two in 8..16384 (omit it for the automatic size, the "
                                            "source height / 2), not {}",
                                            size));
}

void checkFinite(double value, const std::string& where) {
    if (!std::isfinite(value)) throw InputError(where, fmt::format("must be a finite number, not {}", value));
}

std::pair<std::uint32_t, std::uint32_t> parseSize(const std::string& text, const std::string& where) {
    static const std::regex re(R"((\d{1,5})x(\d{1,5}))");
    std::smatch m;
    if (!std::regex_match(text, m, re))
        throw InputError(where, "size must be WIDTHxHEIGHT, e.g. 512x512, not '" + text + "'");
    std::uint32_t w = std::stoul(m[1]), h = std::stoul(m[2]);
    if (w == 0 || h == 0 || w > 16384 || h > 16384) throw InputError(where, "size must be 1..16384 on each side");
    return {w, h};
}

void resolveDisplay(TurntableConfig& c) {
    c.display = colour::resolveDisplay(c.displayRequest, std::getenv("OCIO"));
    if (!c.display.builtin()) return;
    using Tonemap = render::RenderSettings::Tonemap;
    colour::BuiltinView v = colour::BuiltinView::Neutral;
    if (!c.displayRequest.view.empty() && colour::parseBuiltinView(c.display.view, v))
        c.render.tonemap = v == colour::BuiltinView::AcesFitted ? Tonemap::Aces
                           : v == colour::BuiltinView::Raw      ? Tonemap::None
                                                                : Tonemap::Neutral;
    c.display.view = colour::builtinViewName(c.render.tonemap == Tonemap::Aces   ? colour::BuiltinView::AcesFitted
                                             : c.render.tonemap == Tonemap::None ? colour::BuiltinView::Raw
                                                                                 : colour::BuiltinView::Neutral);
}

TurntableConfig turntableDefaults() {
    TurntableConfig c;
    c.bake = bake::BakeSettings{};
    c.render = render::RenderSettings{};
    c.render.msaa = 4;
    c.render.tonemap = render::RenderSettings::Tonemap::Neutral;
    c.keyLight = "auto";
    return c;
}

}  // namespace heliograph::turntable
