#include "pipeline/turntable/turntable_config.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "pipeline/core/error.h"
#include "stages/bake/sky_params.h"
#include "stages/subdivide/refine.h"

namespace heliograph::turntable {
namespace fs = std::filesystem;
using nlohmann::json;

std::pair<std::uint32_t, std::uint32_t> parseSize(const std::string& text, const std::string& where) {
    static const std::regex re(R"((\d{1,5})x(\d{1,5}))");
    std::smatch m;
    if (!std::regex_match(text, m, re))
        throw InputError(where, "size must be WIDTHxHEIGHT, e.g. 512x512, not '" + text + "'");
    std::uint32_t w = std::stoul(m[1]), h = std::stoul(m[2]);
    if (w == 0 || h == 0 || w > 16384 || h > 16384) throw InputError(where, "size must be 1..16384 on each side");
    return {w, h};
}

TurntableConfig loadTurntableConfig(const fs::path& dir) {
    TurntableConfig c;
    // Defaults chosen for lavapipe on a few cores: 64^2 cubes and a 128^2 LUT bake in well under
    // a second each; heliograph.json or the flags ask for more.
    c.bake.cubeSize = 64;
    c.bake.lutSize = 128;
    c.render.msaa = 4;
    const fs::path file = dir / "heliograph.json";
    std::ifstream in(file);
    if (!in) return c;
    json j = json::parse(in, nullptr, false);
    const std::string where = file.string();
    if (j.is_discarded() || !j.is_object()) throw InputError(where, "not a JSON object");
    try {
        if (j.contains("frames")) c.frames = j["frames"].get<std::uint32_t>();
        if (j.contains("size")) std::tie(c.width, c.height) = parseSize(j["size"].get<std::string>(), where + ": size");
        if (j.contains("complexity")) {
            c.complexity = j["complexity"].get<std::string>();
            (void)subdivide::complexityLevel(c.complexity);
        }
        if (j.contains("fps")) c.fps = j["fps"].get<double>();
        if (j.contains("key_light")) {
            const json& k = j["key_light"];
            c.keyLight = k.is_boolean() ? (k.get<bool>() ? "on" : "off") : k.get<std::string>();
            if (c.keyLight != "auto" && c.keyLight != "on" && c.keyLight != "off")
                throw InputError(where, "key_light must be \"auto\", true or false");
        }
        if (j.contains("environment")) {
            const json& e = j["environment"];
            if (e.contains("file")) {
                c.environment.kind = EnvironmentSpec::Kind::File;
                fs::path f = e["file"].get<std::string>();
                c.environment.file = (f.is_relative() ? dir / f : f).lexically_normal();
            } else if (e.contains("sky")) {
                c.environment.kind = EnvironmentSpec::Kind::Sky;
                try {
                    c.environment.sky = bake::parseSkyParams(e["sky"].get<std::string>()).canonical();
                } catch (const std::invalid_argument& x) {
                    throw InputError(where, std::string("environment.sky: ") + x.what());
                }
            } else {
                throw InputError(where, "environment needs \"file\" or \"sky\"");
            }
            c.environment.intensity = e.value("intensity", 1.0f);
            c.environment.origin = "heliograph.json";
        }
        if (j.contains("bake")) {
            const json& b = j["bake"];
            c.bake.cubeSize = b.value("cube_size", c.bake.cubeSize);
            c.bake.lutSize = b.value("lut_size", c.bake.lutSize);
            c.bake.lutSamples = b.value("lut_samples", c.bake.lutSamples);
            c.bake.irradianceSize = b.value("irradiance_size", c.bake.irradianceSize);
            c.bake.irradianceSamples = b.value("irradiance_samples", c.bake.irradianceSamples);
            c.bake.prefilterSamples = b.value("prefilter_samples", c.bake.prefilterSamples);
            c.bake.mips = b.value("mips", c.bake.mips);
            if (c.bake.cubeSize & (c.bake.cubeSize - 1))
                throw InputError(where, "bake.cube_size must be a power of two");
        }
        if (j.contains("render")) {
            const json& r = j["render"];
            c.render.msaa = r.value("msaa", c.render.msaa);
            c.render.exposure = r.value("exposure", c.render.exposure);
            // A misspelt choice is an error, never a silent default.
            auto choice = [&](const char* key, const char* fallback, std::initializer_list<const char*> allowed) {
                std::string v = r.value(key, fallback);
                for (const char* a : allowed)
                    if (v == a) return v;
                throw InputError(
                    where, fmt::format("render.{} must be one of {}, not \"{}\"", key, fmt::join(allowed, "|"), v));
            };
            std::string tm = choice("tonemap", "neutral", {"neutral", "aces", "none"});
            c.render.tonemap = tm == "aces"   ? render::RenderSettings::Tonemap::Aces
                               : tm == "none" ? render::RenderSettings::Tonemap::None
                                              : render::RenderSettings::Tonemap::Neutral;
            std::string bg = choice("background", "environment", {"environment", "color", "transparent"});
            c.render.background = bg == "color"         ? render::RenderSettings::Background::Color
                                  : bg == "transparent" ? render::RenderSettings::Background::Transparent
                                                        : render::RenderSettings::Background::Environment;
            c.render.energyCompensation = choice("shading", "multiscatter", {"multiscatter", "seed"}) != "seed";
            if (r.contains("ambient")) {
                auto a = r["ambient"].get<std::vector<float>>();
                if (a.size() != 3) throw InputError(where, "render.ambient must be [r, g, b]");
                c.render.ambient = {a[0], a[1], a[2]};
            }
        }
        if (j.contains("contact_sheet")) {
            c.sheet.columns = j["contact_sheet"].value("columns", c.sheet.columns);
            c.sheet.thumbWidth = j["contact_sheet"].value("thumb_width", c.sheet.thumbWidth);
        }
    } catch (const json::exception& e) {
        throw InputError(where, std::string("bad value: ") + e.what());
    }
    if (c.frames == 0 || c.frames > 10000) throw InputError(where, "frames must be 1..10000");
    return c;
}

}  // namespace heliograph::turntable
