// heliograph.json, read strictly: every key known (else "did you mean"), every value of its type
// and range, each refusal naming the file, the line:column of the key and the key.
#include "pipeline/turntable/turntable_config.h"

#include "pipeline/core/edit_distance.h"
#include "pipeline/core/error.h"
#include "stages/bake/sky_params.h"
#include "stages/subdivide/refine.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <functional>
#include <map>
#include <sstream>

namespace heliograph::turntable {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Reader {
    fs::path file;
    std::string text;

    // line:column of the first `"key":` in the file (keys are unique enough in a config file).
    SourceLocation at(const std::string& key) const {
        SourceLocation where{file.string(), 0, 0};
        const std::string quoted = "\"" + key + "\"";
        for (std::size_t pos = text.find(quoted); pos != std::string::npos; pos = text.find(quoted, pos + 1)) {
            std::size_t after = text.find_first_not_of(" \t\r\n", pos + quoted.size());
            if (after == std::string::npos || text[after] != ':') continue;
            return locate(pos);
        }
        return where;
    }
    SourceLocation locate(std::size_t byte) const {
        SourceLocation where{file.string(), 1, 1};
        for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
            if (text[i] == '\n') ++where.line, where.column = 1;
            else ++where.column;
        }
        return where;
    }
    [[noreturn]] void fail(const std::string& key, const std::string& message) const {
        throw InputError(at(key.substr(key.rfind('.') + 1)), "\"" + key + "\": " + message);
    }
};

using Handler = std::function<void(const json&, const std::string& key)>;
using Section = std::map<std::string, Handler>;

// Every key of `object` must be one of `known`; a near miss (or the same name in another
// section) is suggested.
void readSection(const Reader& r, const json& object, const std::string& prefix, const Section& known,
                 const std::map<std::string, std::vector<std::string>>& elsewhere) {
    if (!object.is_object()) r.fail(prefix.empty() ? "heliograph.json" : prefix, "expected an object");
    for (const auto& [key, value] : object.items()) {
        const std::string full = prefix.empty() ? key : prefix + "." + key;
        auto it = known.find(key);
        if (it != known.end()) {
            it->second(value, full);
            continue;
        }
        std::string hint;
        if (auto e = elsewhere.find(key); e != elsewhere.end() && !e->second.empty()) hint = e->second.front();
        for (const auto& [name, h] : known)
            if (hint.empty() && editDistance(key, name) <= 2) hint = prefix.empty() ? name : prefix + "." + name;
        r.fail(full, "not a heliograph.json key" + (hint.empty() ? std::string() : " (did you mean \"" + hint + "\"?)"));
    }
}

template <typename T>
T integer(const Reader& r, const json& v, const std::string& key, std::int64_t lo, std::int64_t hi) {
    if (!v.is_number_integer()) r.fail(key, "expected an integer, got " + v.dump());
    const std::int64_t x = v.get<std::int64_t>();
    if (x < lo || x > hi) r.fail(key, fmt::format("must be in {}..{}, not {}", lo, hi, x));
    return T(x);
}

double number(const Reader& r, const json& v, const std::string& key) {
    if (!v.is_number()) r.fail(key, "expected a number, got " + v.dump());
    return v.get<double>();
}

std::string text(const Reader& r, const json& v, const std::string& key) {
    if (!v.is_string()) r.fail(key, "expected a string, got " + v.dump());
    return v.get<std::string>();
}

std::string choice(const Reader& r, const json& v, const std::string& key, std::initializer_list<const char*> allowed) {
    const std::string s = text(r, v, key);
    std::string all;
    for (const char* a : allowed) {
        if (s == a) return s;
        all += (all.empty() ? "" : " | ") + std::string(a);
    }
    r.fail(key, "must be " + all + ", not \"" + s + "\"");
}

void readEnvironment(const Reader& r, const json& e, TurntableConfig& c, const fs::path& dir) {
    Section known = {
        {"file",
         [&](const json& v, const std::string& k) {
             c.environment.kind = EnvironmentSpec::Kind::File;
             fs::path f = text(r, v, k);
             c.environment.file = (f.is_relative() ? dir / f : f).lexically_normal();
         }},
        {"sky",
         [&](const json& v, const std::string& k) {
             c.environment.kind = EnvironmentSpec::Kind::Sky;
             try {
                 c.environment.sky = bake::parseSkyParams(text(r, v, k)).canonical();
             } catch (const std::invalid_argument& x) {
                 r.fail(k, x.what());
             }
         }},
        {"intensity", [&](const json& v, const std::string& k) { c.environment.intensity = float(number(r, v, k)); }},
    };
    readSection(r, e, "environment", known, {});
    if (e.contains("file") == e.contains("sky")) r.fail("environment", "needs exactly one of \"file\" and \"sky\"");
    c.environment.origin = "heliograph.json";
}

void readBake(const Reader& r, const json& b, TurntableConfig& c) {
    auto count = [&](std::uint32_t& dst, std::int64_t lo, std::int64_t hi) {
        return [&, lo, hi](const json& v, const std::string& k) { dst = integer<std::uint32_t>(r, v, k, lo, hi); };
    };
    Section known = {
        {"cube_size",
         [&](const json& v, const std::string& k) {
             c.bake.cubeSize = integer<std::uint32_t>(r, v, k, 0, 16384);
             try {
                 checkCubeSize(c.bake.cubeSize, k);
             } catch (const InputError& e) {
                 r.fail(k, e.message());
             }
         }},
        {"lut_size", count(c.bake.lutSize, 16, 4096)},
        {"lut_samples", count(c.bake.lutSamples, 1, 1 << 20)},
        {"irradiance_size", count(c.bake.irradianceSize, 1, 4096)},
        {"irradiance_samples", count(c.bake.irradianceSamples, 1, 1 << 24)},
        {"prefilter_samples", count(c.bake.prefilterSamples, 1, 1 << 24)},
        {"mips", count(c.bake.mips, 0, 16)},
    };
    readSection(r, b, "bake", known, {});
}

void readRender(const Reader& r, const json& j, TurntableConfig& c) {
    render::RenderSettings& s = c.render;
    Section known = {
        {"msaa",
         [&](const json& v, const std::string& k) {
             s.msaa = integer<std::uint32_t>(r, v, k, 1, 8);
             if (s.msaa != 1 && s.msaa != 4 && s.msaa != 8) r.fail(k, "must be 1, 4 or 8");
         }},
        {"exposure",
         [&](const json& v, const std::string& k) {
             s.exposure = float(number(r, v, k));
             if (std::fabs(s.exposure) > 64) r.fail(k, "must be an EV in -64..64");
         }},
        {"tonemap",
         [&](const json& v, const std::string& k) {
             const std::string t = choice(r, v, k, {"neutral", "aces", "none"});
             s.tonemap = t == "aces"   ? render::RenderSettings::Tonemap::Aces
                         : t == "none" ? render::RenderSettings::Tonemap::None
                                       : render::RenderSettings::Tonemap::Neutral;
         }},
        {"background",
         [&](const json& v, const std::string& k) {
             const std::string b = choice(r, v, k, {"environment", "color", "transparent"});
             s.background = b == "color"         ? render::RenderSettings::Background::Color
                            : b == "transparent" ? render::RenderSettings::Background::Transparent
                                                 : render::RenderSettings::Background::Environment;
         }},
        {"ambient",
         [&](const json& v, const std::string& k) {
             if (!v.is_array() || v.size() != 3) r.fail(k, "expected [r, g, b]");
             for (int i = 0; i < 3; ++i) s.ambient[i] = float(number(r, v[i], k));
         }},
        {"shading",
         [&](const json& v, const std::string& k) {
             s.energyCompensation = choice(r, v, k, {"multiscatter", "seed"}) != "seed";
         }},
    };
    readSection(r, j, "render", known, {});
}

}  // namespace

TurntableConfig loadTurntableConfig(const fs::path& dir) {
    TurntableConfig c = turntableDefaults();
    Reader r{dir / "heliograph.json", {}};
    std::ifstream in(r.file, std::ios::binary);
    if (!in) return c;
    std::stringstream ss;
    ss << in.rdbuf();
    r.text = ss.str();
    json j;
    try {
        j = json::parse(r.text);
    } catch (const json::parse_error& e) {
        // nlohmann's message without its "[json.exception.parse_error.101] parse error at ..." prefix.
        std::string what = e.what();
        if (auto p = what.find(": "); p != std::string::npos) what = what.substr(p + 2);
        throw InputError(r.locate(e.byte ? e.byte - 1 : 0), "not valid JSON: " + what);
    }
    if (!j.is_object()) throw InputError(r.file.string(), "expected a JSON object");
    Section top = {
        {"frames", [&](const json& v, const std::string& k) { c.frames = integer<std::uint32_t>(r, v, k, 1, 100000); }},
        {"start_frame",
         [&](const json& v, const std::string& k) { c.frameFiles.first = integer<std::uint32_t>(r, v, k, 0, 9999999); }},
        {"size",
         [&](const json& v, const std::string& k) {
             std::tie(c.width, c.height) = parseSize(text(r, v, k), r.file.string() + ": \"size\"");
         }},
        {"complexity",
         [&](const json& v, const std::string& k) {
             c.complexity = choice(r, v, k, {"low", "medium", "high", "veryhigh"});
             c.level = subdivide::complexityLevel(c.complexity);
         }},
        {"fps",
         [&](const json& v, const std::string& k) {
             c.fps = number(r, v, k);
             if (!(c.fps > 0 && c.fps <= 1000)) r.fail(k, "must be in (0, 1000]");
         }},
        {"key_light",
         [&](const json& v, const std::string& k) {
             if (v.is_boolean()) c.keyLight = v.get<bool>() ? "on" : "off";
             else if (choice(r, v, k, {"auto"}) == "auto") c.keyLight = "auto";
         }},
        {"shadows",
         [&](const json& v, const std::string& k) {
             if (!v.is_boolean()) r.fail(k, "expected true or false");
             c.shadows = v.get<bool>();
         }},
        {"video",
         [&](const json& v, const std::string& k) {
             c.video = video::parseVideoFormat(choice(r, v, k, {"mp4", "webm", "gif", "none"}));
         }},
        {"thumbnails",
         [&](const json& v, const std::string& k) {
             if (!v.is_boolean()) r.fail(k, "expected true or false");
             c.thumbnails = v.get<bool>();
         }},
        {"ocio",
         [&](const json& v, const std::string& k) {
             fs::path f = text(r, v, k);
             c.displayRequest.ocio = f == "builtin" || f.is_absolute() ? f.string() : (dir / f).lexically_normal().string();
         }},
        {"asset_root",
         [&](const json& v, const std::string& k) {
             // One directory or a list of them, relative to DIR: the roots --asset-root gives.
             std::vector<json> items = v.is_array() ? v.get<std::vector<json>>() : std::vector<json>{v};
             if (items.empty()) r.fail(k, "expected a directory or a list of directories, got []");
             c.assetRoots.clear();
             for (const auto& item : items) {
                 fs::path f = text(r, item, k);
                 fs::path d = (f.is_relative() ? dir / f : f).lexically_normal();
                 std::error_code ec;
                 if (!fs::is_directory(d, ec)) r.fail(k, d.string() + ": no such directory");
                 c.assetRoots.push_back(fs::absolute(d).lexically_normal());
             }
         }},
        {"display", [&](const json& v, const std::string& k) { c.displayRequest.display = text(r, v, k); }},
        {"view", [&](const json& v, const std::string& k) { c.displayRequest.view = text(r, v, k); }},
        {"environment", [&](const json& v, const std::string&) { readEnvironment(r, v, c, dir); }},
        {"bake", [&](const json& v, const std::string&) { readBake(r, v, c); }},
        {"render", [&](const json& v, const std::string&) { readRender(r, v, c); }},
        {"contact_sheet",
         [&](const json& v, const std::string&) {
             readSection(r, v, "contact_sheet",
                         {{"columns",
                           [&](const json& x, const std::string& k) {
                               c.sheet.columns = integer<std::uint32_t>(r, x, k, 1, 1024);
                           }},
                          {"thumb_width",
                           [&](const json& x, const std::string& k) {
                               c.sheet.thumbWidth = integer<std::uint32_t>(r, x, k, 1, 4096);
                           }}},
                         {});
         }},
    };
    // Keys that belong to a section, written at the top level.
    const std::map<std::string, std::vector<std::string>> elsewhere = {
        {"shading", {"render.shading"}},     {"tonemap", {"render.tonemap"}}, {"msaa", {"render.msaa"}},
        {"exposure", {"render.exposure"}},   {"background", {"render.background"}},
        {"cube_size", {"bake.cube_size"}},   {"lut_size", {"bake.lut_size"}}, {"file", {"environment.file"}},
        {"sky", {"environment.sky"}},        {"columns", {"contact_sheet.columns"}}};
    readSection(r, j, "", top, elsewhere);
    return c;
}

}  // namespace heliograph::turntable
