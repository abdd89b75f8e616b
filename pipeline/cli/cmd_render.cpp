// heliograph render: a PBR turntable of one scene, lit by --env HDR, --sky PARAMS, the scene's
// DomeLight, or (none of them) a constant ambient colour: the options parsed and checked here,
// the work done by pipeline/turntable/scene_render.h through the engine and its cache.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "pipeline/cli/commands.h"
#include "pipeline/core/error.h"
#include "pipeline/turntable/scene_render.h"
#include "stages/bake/sky_params.h"
#include "stages/subdivide/refine.h"

namespace heliograph::cli {
namespace fs = std::filesystem;

namespace {

struct RenderArgs {
    std::string scene;
    std::string env;
    std::string sky;
    std::string output;
    std::string size = "1024x1024";
    std::string spin = "object";
    std::string background = "env";
    std::string backgroundColor;
    std::string tonemap = "neutral";
    std::string shading = "multiscatter";
    std::string complexity = "low";
    std::string cache;
    SceneReadArgs read;  // --variant, --variant-fallback, --session-layer, --asset-root
    std::string video, ocio, display, view;     // --video, --ocio, --display, --view
    double fps = 0;
    bool thumbnails = false;
    std::uint32_t frames = 36;
    std::uint32_t msaa = 4;
    float exposure = 0.0f;
    bool keyLightOn = false, keyLightOff = false;
    std::uint32_t startFrame = 1;
    bool shadows = true;
    bool exr = false;
    bool json = false;
    bool force = false;
    render::RenderSettings s;
    GpuOptions gpu;
};

// "WxH": two decimal numbers in 1..16384 around one 'x' (or 'X'), nothing else (no signs, spaces,
// or digits past what a side can hold: "4294967360x64" is not 64x64).
void parseSize(const std::string& text, std::uint32_t& w, std::uint32_t& h) {
    auto side = [](std::string_view digits, std::uint32_t& out) {
        if (digits.empty() || digits.size() > 5 || digits.find_first_not_of("0123456789") != std::string_view::npos)
            return false;
        auto r = std::from_chars(digits.data(), digits.data() + digits.size(), out);
        return r.ec == std::errc() && out >= 1 && out <= 16384;
    };
    const std::size_t x = text.find_first_of("xX");
    std::uint32_t a = 0, b = 0;
    if (x == std::string::npos || !side(std::string_view(text).substr(0, x), a) ||
        !side(std::string_view(text).substr(x + 1), b))
        throw InputError("--size", "expected WxH with sides in 1..16384, got '" + text + "'");
    w = a, h = b;
}

glm::vec3 parseColor(const std::string& text) {
    float r, g, b;
    char extra;
    if (std::sscanf(text.c_str(), "%f,%f,%f%c", &r, &g, &b, &extra) != 3 || !std::isfinite(r) || !std::isfinite(g) ||
        !std::isfinite(b) || r < 0 || g < 0 || b < 0)
        throw InputError("--background-color", "expected R,G,B (linear, finite, not negative), got '" + text + "'");
    return {r, g, b};
}

// Frames done: a bar on a terminal (stdout and stderr both), a JSON line a frame with --json,
// nothing when stdout is a file or a pipe (the summary says it all).
class Progress {
public:
    Progress(std::uint32_t total, bool json)
        : total_(total), tty_(isatty(fileno(stdout)) && isatty(fileno(stderr))), json_(json) {}
    void frame(std::uint32_t done, double gpuMs) {
        if (json_) {
            std::fprintf(stderr, "%s\n",
                         nlohmann::json({{"event", "frame"}, {"frames_done", done}, {"frames_total", total_}, {"gpu_ms", gpuMs}})
                             .dump()
                             .c_str());
        } else if (tty_) {
            const int width = 30;
            int filled = int(std::lround(double(done) / total_ * width));
            std::fprintf(stderr, "\r  [%s%s] %u/%u frames", std::string(filled, '#').c_str(),
                         std::string(width - filled, ' ').c_str(), done, total_);
            if (done == total_) std::fprintf(stderr, "\n");
        }
        std::fflush(stderr);
    }

private:
    std::uint32_t total_;
    bool tty_, json_;
};

// The options as a request: every refusal of bad input happens here or in renderScene before
// the first frame, and before anything is printed.
turntable::SceneRenderRequest renderRequest(const RenderArgs& a) {
    if (!a.env.empty() && !a.sky.empty()) throw InputError("render", "give at most one of --env and --sky");
    turntable::checkFrames(a.frames, "--frames");
    if (!std::isfinite(a.exposure) || std::fabs(a.exposure) > 64)
        throw InputError("--exposure", fmt::format("must be a finite EV in -64..64, got {}", a.exposure));
    if (a.keyLightOn && a.keyLightOff) throw InputError("render", "give at most one of --key-light and --no-key-light");
    turntable::SceneRenderRequest rq;
    rq.scene = a.scene;
    rq.importOptions = importOptions(a.read, a.scene);
    // run's defaults (turntable_config.h), but for the frame count, size and complexity.
    turntable::TurntableConfig& c = rq.config;
    c = turntable::turntableDefaults();
    render::RenderSettings& s = c.render;
    s.camera = a.s.camera;
    parseSize(a.size, c.width, c.height);
    c.frames = a.frames;
    c.complexity = a.complexity;
    c.level = subdivide::complexityLevel(a.complexity);
    c.keyLight = a.keyLightOn ? "on" : a.keyLightOff ? "off" : "auto";
    c.shadows = a.shadows;
    c.frameFiles = {"frame.####.png", a.startFrame, a.exr};
    s.msaa = a.msaa;
    s.exposure = a.exposure;
    s.spin = a.spin == "camera"        ? render::RenderSettings::Spin::Camera
             : a.spin == "environment" ? render::RenderSettings::Spin::Environment
                                       : render::RenderSettings::Spin::Object;
    s.background = a.background == "color"         ? render::RenderSettings::Background::Color
                   : a.background == "transparent" ? render::RenderSettings::Background::Transparent
                                                   : render::RenderSettings::Background::Environment;
    if (!a.backgroundColor.empty()) s.backgroundColor = parseColor(a.backgroundColor);
    s.tonemap = a.tonemap == "aces"   ? render::RenderSettings::Tonemap::Aces
                : a.tonemap == "none" ? render::RenderSettings::Tonemap::None
                                      : render::RenderSettings::Tonemap::Neutral;
    s.energyCompensation = a.shading != "seed";
    if (!a.sky.empty()) {
        try {
            rq.environment.sky = bake::parseSkyParams(a.sky).canonical();
        } catch (const std::invalid_argument& e) {
            throw InputError("--sky", e.what());
        }
        rq.environment.kind = turntable::EnvironmentSpec::Kind::Sky;
        rq.environment.origin = "--sky";
        rq.environmentLabel = "SkyLight";
    } else if (!a.env.empty()) {
        rq.environment.kind = turntable::EnvironmentSpec::Kind::File;
        rq.environment.file = fs::absolute(a.env).lexically_normal();
        rq.environment.origin = "--env";
        rq.environmentLabel = a.env;
        std::error_code ec;
        if (!fs::is_regular_file(rq.environment.file, ec)) throw InputError(a.env, "no such file");
    }
    if (!a.video.empty()) c.video = video::parseVideoFormat(a.video);
    if (a.fps != 0) {
        if (!(a.fps > 0 && a.fps <= 1000)) throw InputError("--fps", "must be in (0, 1000]");
        c.fps = a.fps;
    }
    c.thumbnails = a.thumbnails;
    c.displayRequest = {a.ocio, a.display, a.view};
    turntable::resolveDisplay(c);
    rq.out = a.output;
    rq.force = a.force;
    rq.cache = a.cache;
    rq.device = {a.gpu.device, a.gpu.validation};
    return rq;
}

nlohmann::json renderJson(const RenderArgs& a, const turntable::SceneRenderRequest& rq, const turntable::SceneRender& r,
                          double wall) {
    nlohmann::json frames = nlohmann::json::array();
    double gpuTotal = 0;
    for (const auto& f : r.info.at("frames")) {
        frames.push_back({{"frame", f.at("frame")}, {"file", f.at("file")}, {"gpu_ms", f.at("gpu_ms")},
                          {"wall_ms", f.at("wall_ms")}});
        gpuTotal += f.at("gpu_ms").get<double>();
    }
    const auto& camera = r.info.at("camera");
    return {{"scene", a.scene},
            {"output", a.output},
            {"device", r.info.at("device")},
            {"environment", r.environment},
            {"camera", camera.value("from_scene", false) ? camera.at("name") : nlohmann::json(nullptr)},
            {"width", rq.config.width},
            {"height", rq.config.height},
            {"msaa", r.info.at("msaa")},
            {"shading", a.shading},
            {"main_pass", r.info.at("main_pass")},
            {"complexity", rq.config.level},
            {"from_cache", r.fromCache},
            {"frames", frames},
            {"display", r.info.value("display", nlohmann::json())},
            {"video", rq.config.video == video::VideoFormat::None ? nlohmann::json(nullptr)
                                                                 : nlohmann::json(video::fileName(rq.config.video))},
            {"thumbnails", rq.config.thumbnails},
            {"timings",
             {{"bake_ms", r.bakeMs},
              {"setup_ms", r.info.at("setup_ms")},
              {"gpu_total_ms", gpuTotal},
              {"total_wall_s", wall}}}};
}

}  // namespace

Command registerRender(CLI::App& app) {
    auto* cmd =
        app.add_subcommand("render", "render a PBR turntable of a USD or glTF scene (PNG frames, contact sheet)");
    auto a = std::make_shared<RenderArgs>();
    cmd->add_option("scene", a->scene, "scene file (.usda .usd .usdz .gltf .glb)")->required();
    cmd->add_option("--env", a->env, "lat-long HDR environment (.hdr, .exr); overrides the scene's DomeLight");
    cmd->add_option("--sky", a->sky,
                    "procedural SkyLight: \"sun=ELEV,AZIM zenith=R,G,B horizon=R,G,B ground=R,G,B ...\"");
    cmd->add_option("-o,--output", a->output, "output directory (replaced atomically)")->required();
    cmd->add_option("--frames", a->frames, "frames in the turntable (36)");
    cmd->add_option("--size", a->size, "image size WxH (1024x1024)");
    cmd->add_option("--camera", a->s.camera, "scene camera to render through (default: the only one, else framed)");
    cmd->add_option("--spin", a->spin, "what turns: camera | object (default) | environment")
        ->check(CLI::IsMember({"camera", "object", "environment"}));
    cmd->add_option("--background", a->background, "env | color | transparent")
        ->check(CLI::IsMember({"env", "color", "transparent"}));
    cmd->add_option("--background-color", a->backgroundColor, "flat background R,G,B, linear (0.18,0.18,0.18)");
    cmd->add_option("--tonemap", a->tonemap, "neutral (Khronos PBR Neutral) | aces | none")
        ->check(CLI::IsMember({"neutral", "aces", "none"}));
    cmd->add_option("--shading", a->shading,
                    "multiscatter (energy-compensated split sum, default) | seed (the seed's IBL term for term)")
        ->check(CLI::IsMember({"multiscatter", "seed"}));
    cmd->add_option("--exposure", a->exposure, "exposure in EV before tone mapping (0)");
    cmd->add_option("--complexity", a->complexity, "subdivision: low | medium | high | veryhigh")
        ->check(CLI::IsMember({"low", "medium", "high", "veryhigh"}));
    cmd->add_option("--msaa", a->msaa, "samples per pixel: 1 | 4 | 8 (clamped to the device)")
        ->check(CLI::IsMember({1u, 4u, 8u}));
    cmd->add_flag("--key-light", a->keyLightOn,
                  "add the key light even to a scene with lights or an environment (default: only to a scene with no "
                  "light of its own, no DomeLight, and no --env or --sky)");
    cmd->add_flag("--no-key-light", a->keyLightOff, "never add the key light");
    cmd->add_option("--start-frame", a->startFrame,
                    "number of the first frame: frames are frame.####.png from it, usdrecord's frame format (1)")
        ->check(CLI::Range(0u, 9999999u));
    cmd->add_flag("--shadows,!--no-shadows", a->shadows,
                  "shadow map for the key light or the brightest distant light (default on)");
    cmd->add_flag("--exr", a->exr, "also write linear EXR frames");
    cmd->add_option("--video", a->video, "also the turntable as a video: mp4 (H.264) | webm (VP9) | gif | none")
        ->check(CLI::IsMember({"mp4", "webm", "gif", "none"}));
    cmd->add_option("--fps", a->fps, "frame rate of the video and of the turntable (24)");
    cmd->add_flag("--thumbnails", a->thumbnails,
                  "also a USD asset's thumbnail, six cards and NAME_thumbnail.usda (into the output directory)");
    cmd->add_option("--ocio", a->ocio, "OpenColorIO config (default $OCIO, else the built-in one; 'builtin' forces it)");
    cmd->add_option("--display", a->display, "OCIO display (default: the config's)");
    cmd->add_option("--view", a->view, "OCIO view (default: the config's; built-in: Neutral | ACES fitted | Raw)");
    cmd->add_flag("--json", a->json, "print a JSON summary with per-frame GPU times (progress: JSON lines on stderr)");
    cmd->add_option("--cache", a->cache, "artifact cache directory (default $XDG_CACHE_HOME/heliograph)");
    addSceneReadOptions(*cmd, a->read);
    cmd->add_flag("--force", a->force, "replace the output directory even if it holds files Heliograph did not write");
    addGpuOptions(*cmd, a->gpu);

    return [a]() {
        auto wallStart = std::chrono::steady_clock::now();
        turntable::SceneRenderRequest rq = renderRequest(*a);
        Progress progress(rq.config.frames, a->json);
        rq.frameDone = [&](const engine::StepReport& r) { progress.frame(r.done, r.milliseconds); };
        rq.warn = [](const std::string& w) { std::fprintf(stderr, "heliograph: warning: %s\n", w.c_str()); };
        turntable::SceneRender r = turntable::renderScene(rq);
        const std::uint32_t msaa = r.info.at("msaa").get<std::uint32_t>();
        const std::string device = r.info.at("device").get<std::string>();
        if (msaa != a->msaa)
            std::fprintf(stderr, "heliograph: warning: --msaa %u is not supported by %s; using %u\n", a->msaa,
                         device.c_str(), msaa);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
        if (a->json) std::cout << renderJson(*a, rq, r, wall).dump(2) << "\n";
        else
            std::cout << fmt::format(
                "rendered {} frames of {} ({}x{}, {}x MSAA, environment: {}) -> {} on {} in {:.2f} s{}\n",
                rq.config.frames, a->scene, rq.config.width, rq.config.height, msaa, r.environment, a->output, device,
                wall, r.fromCache ? " (from the cache)" : "");
        return r.device ? gpuExitStatus(*r.device) : 0;
    };
}

}  // namespace heliograph::cli
