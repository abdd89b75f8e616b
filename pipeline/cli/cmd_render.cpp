// heliograph render: a PBR turntable of one scene, lit by --env HDR, --sky PARAMS, the scene's
// DomeLight, or (none of them) a constant ambient colour. Frames, optional EXRs and a contact
// sheet are written into a staging directory and moved into place only when all succeeded.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "formats/image/image_writers.h"
#include "formats/image/latlong_loader.h"
#include "pipeline/cli/commands.h"
#include "pipeline/core/atomic_file.h"
#include "pipeline/core/background_tasks.h"
#include "pipeline/core/error.h"
#include "stages/bake/baker.h"
#include "stages/bake/lut_cache.h"
#include "stages/bake/sky_params.h"
#include "stages/import/import_scene.h"
#include "stages/render/turntable.h"
#include "stages/render/view_setup.h"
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
    std::vector<std::string> variants;          // USD --variant SET=NAME
    std::vector<std::string> variantFallbacks;  // USD --variant-fallback SET=NAME[,NAME...]
    std::string sessionLayer;                   // USD --session-layer FILE
    std::uint32_t frames = 36;
    std::uint32_t msaa = 4;
    float exposure = 0.0f;
    bool keyLight = true;
    bool shadows = true;
    bool exr = false;
    bool json = false;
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

// The scene's first DomeLight, if any.
const scene::Light* domeLight(const scene::Scene& s) {
    for (const auto& l : s.lights)
        if (l.type == scene::LightType::Dome) return &l;
    return nullptr;
}

glm::mat3 rotationOf(const glm::dmat4& m) {
    glm::mat3 r(m);
    for (int i = 0; i < 3; ++i) r[i] = glm::length(r[i]) > 0 ? glm::normalize(r[i]) : r[i];
    return r;
}

class Progress {
public:
    Progress(std::uint32_t total, bool quiet) : total_(total), tty_(isatty(fileno(stderr))), quiet_(quiet) {}
    void frame(std::uint32_t done, double gpuMs) {
        if (quiet_) return;
        if (tty_) {
            const int width = 30;
            int filled = int(std::lround(double(done) / total_ * width));
            std::fprintf(stderr, "\r  [%s%s] %u/%u frames", std::string(filled, '#').c_str(),
                         std::string(width - filled, ' ').c_str(), done, total_);
            if (done == total_) std::fprintf(stderr, "\n");
        } else {
            std::fprintf(stderr, "frame %u/%u (gpu %.1f ms)\n", done, total_, gpuMs);
        }
        std::fflush(stderr);
    }

private:
    std::uint32_t total_;
    bool tty_, quiet_;
};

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
    cmd->add_option("--spin", a->spin, "what turns: camera | object | environment")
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
    cmd->add_flag("--key-light,!--no-key-light", a->keyLight,
                  "add a key directional light when the scene has no lights of its own (default on)");
    cmd->add_flag("--shadows,!--no-shadows", a->shadows, "shadow map for the key directional light (default on)");
    cmd->add_flag("--exr", a->exr, "also write linear EXR frames");
    cmd->add_flag("--json", a->json, "print a JSON summary with per-frame GPU times");
    cmd->add_option("--cache", a->cache, "cache directory for the BRDF LUT (default $XDG_CACHE_HOME/heliograph)");
    cmd->add_option("--variant", a->variants, "USD variant selection SET=NAME (repeatable)");
    cmd->add_option("--variant-fallback", a->variantFallbacks,
                    "USD variant fallback SET=NAME[,NAME...] for sets with no selection (repeatable; default none)");
    cmd->add_option("--session-layer", a->sessionLayer, "USD layer composed over the scene's layers (a session layer)");
    addGpuOptions(*cmd, a->gpu);

    return [a]() {
        auto wallStart = std::chrono::steady_clock::now();
        if (!a->env.empty() && !a->sky.empty()) throw InputError("render", "give at most one of --env and --sky");
        if (a->frames == 0 || a->frames > 100000) throw InputError("--frames", "must be in 1..100000");
        if (!std::isfinite(a->exposure) || std::fabs(a->exposure) > 64)
            throw InputError("--exposure", fmt::format("must be a finite EV in -64..64, got {}", a->exposure));
        render::RenderSettings s = a->s;
        parseSize(a->size, s.width, s.height);
        s.frames = a->frames;
        s.msaa = a->msaa;
        s.exposure = a->exposure;
        s.keyLight = a->keyLight;
        s.shadows = a->shadows;
        s.complexity = subdivide::complexityLevel(a->complexity);
        s.spin = a->spin == "camera"        ? render::RenderSettings::Spin::Camera
                 : a->spin == "environment" ? render::RenderSettings::Spin::Environment
                                            : render::RenderSettings::Spin::Object;
        s.background = a->background == "color"         ? render::RenderSettings::Background::Color
                       : a->background == "transparent" ? render::RenderSettings::Background::Transparent
                                                        : render::RenderSettings::Background::Environment;
        if (!a->backgroundColor.empty()) s.backgroundColor = parseColor(a->backgroundColor);
        s.tonemap = a->tonemap == "aces"   ? render::RenderSettings::Tonemap::Aces
                    : a->tonemap == "none" ? render::RenderSettings::Tonemap::None
                                           : render::RenderSettings::Tonemap::Neutral;
        s.energyCompensation = a->shading != "seed";
        std::optional<bake::SkyParams> sky;
        if (!a->sky.empty()) {
            try {
                sky = bake::parseSkyParams(a->sky);
            } catch (const std::invalid_argument& e) {
                throw InputError("--sky", e.what());
            }
        }

        // Everything that can fail on bad input happens before the first GPU call or file, and
        // before any warning is printed: a refusal is the only line on stderr.
        import::ImportOptions importOptions;
        for (const auto& v : a->variants) {
            auto [set, sel] = import::parseVariantSelection(v, "--variant");
            importOptions.variantSelections[set] = sel;
        }
        for (const auto& v : a->variantFallbacks) {
            auto [set, names] = import::parseVariantFallback(v, "--variant-fallback");
            importOptions.variantFallbacks[set] = names;
        }
        importOptions.sessionLayer = a->sessionLayer;
        scene::Scene scene = import::importScene(a->scene, importOptions);
        // A --camera that names no camera (the renderer would say so only after the bake).
        const render::BaseCamera camera = render::chooseCamera(scene, s, render::sceneSphere(scene));
        std::optional<image::LatLongImage> latlong;
        std::string envSource = "none (constant ambient)";
        const scene::Light* dome = domeLight(scene);
        float envIntensity = 1.0f;
        if (!a->env.empty()) {
            latlong = image::loadLatLong(a->env);
            envSource = a->env;
        } else if (!sky && dome && !dome->textureFile.empty()) {
            latlong = image::loadLatLong(dome->textureFile);
            envSource = "DomeLight " + dome->name + " (" + dome->textureFile + ")";
            envIntensity = dome->intensity * std::exp2(dome->exposure);
            s.environmentTint = dome->color;
            s.environmentRotation = rotationOf(dome->worldTransform);
        } else if (sky) {
            envSource = "SkyLight";
        }
        // An environment given on the command line is +Y up; a Z-up stage turns it to +Z.
        if ((!a->env.empty() || sky) && scene.upAxis == scene::UpAxis::Z)
            s.environmentRotation = glm::mat3(1, 0, 0, 0, 0, 1, 0, -1, 0);
        for (const auto& w : scene.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
        if (s.spin == render::RenderSettings::Spin::Environment && !latlong && !sky)
            std::fprintf(stderr,
                         "warning: --spin environment: there is no environment to turn (no --env, --sky or "
                         "DomeLight texture); every frame is the same\n");

        auto device = gpu::Device::create({a->gpu.device, a->gpu.validation});
        auto pool = std::make_shared<gpu::TexturePool>(device);
        EnvironmentPtr env;
        double bakeMs = 0;
        if (latlong || sky) {
            auto t0 = std::chrono::steady_clock::now();
            bake::Baker baker(device, pool);
            bake::BakeSettings bs;
            fs::path cacheDir = a->cache.empty() ? bake::defaultCacheDir() : fs::path(a->cache);
            bake::LutLookup lut = bake::loadOrBakeLut(baker, bs, cacheDir);
            bake::BakeResult r = latlong ? baker.bakeLatLong(latlong->image.pixels.data(), latlong->image.width,
                                                             latlong->image.height, bs, lut.lut, latlong->path)
                                         : baker.bakeSky(*sky, bs, lut.lut);
            env = envIntensity != 1.0f ? withIntensity(r.environment, envIntensity) : r.environment;
            bakeMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        }

        render::TurntableRenderer renderer(device, pool);
        auto t0 = std::chrono::steady_clock::now();
        renderer.setScene(scene, s);
        const double setupMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        for (const auto& w : renderer.warnings()) std::fprintf(stderr, "warning: %s\n", w.c_str());
        if (renderer.effectiveMsaa(s.msaa) != s.msaa)
            std::fprintf(stderr, "warning: --msaa %u is not supported by %s; using %u\n", s.msaa,
                         device->info().name.c_str(), renderer.effectiveMsaa(s.msaa));

        StagedDirectory out(a->output);
        const std::uint32_t columns = static_cast<std::uint32_t>(std::ceil(std::sqrt(double(s.frames))));
        const std::uint32_t thumbWidth = std::min(256u, s.width);
        std::vector<render::RenderedFrame> thumbs(s.frames);
        nlohmann::json frames = nlohmann::json::array();
        Progress progress(s.frames, a->json);
        double gpuTotal = 0;
        // Frame i's files are encoded while frame i + 1 renders (at most two frames held).
        BackgroundTasks writes(2);
        for (std::uint32_t i = 0; i < s.frames; ++i) {
            auto f = std::make_shared<render::RenderedFrame>(renderer.renderFrame(i, s, env, /*keepLinear=*/a->exr));
            const std::string stem = fmt::format("frame_{:04d}", i + 1);
            writes.submit([&, f, i, stem] {
                image::writePng(out.path() / (stem + ".png"), f->srgba8, int(f->width), int(f->height), 4);
                if (a->exr) {
                    image::FloatImage img{int(f->width), int(f->height), 4, std::move(f->linearRgba)};
                    image::writeExr(out.path() / (stem + ".exr"), img);
                }
                // Keep a thumbnail only: 36 full frames would hold hundreds of MB.
                render::RenderedFrame& thumb = thumbs[i];
                thumb.index = f->index;
                thumb.srgba8 = render::contactSheet({*f}, 1, thumbWidth);
                thumb.width = thumbWidth;
                thumb.height = render::contactSheetHeight({*f}, 1, thumbWidth);
            });
            gpuTotal += f->gpuMs;
            frames.push_back({{"frame", i + 1}, {"file", stem + ".png"}, {"gpu_ms", f->gpuMs}, {"wall_ms", f->wallMs}});
            progress.frame(i + 1, f->gpuMs);
        }
        writes.wait();
        image::writePng(out.path() / "contact_sheet.png", render::contactSheet(thumbs, columns, thumbWidth),
                        int(columns * thumbWidth), int(render::contactSheetHeight(thumbs, columns, thumbWidth)), 4);
        out.commit();
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
        if (a->json) {
            nlohmann::json j = {
                {"scene", a->scene},
                {"output", a->output},
                {"device", device->info().name},
                {"environment", envSource},
                {"camera", camera.fromScene ? nlohmann::json(camera.name) : nlohmann::json(nullptr)},
                {"width", s.width},
                {"height", s.height},
                {"msaa", renderer.effectiveMsaa(s.msaa)},
                {"shading", a->shading},
                {"main_pass", render::describe(renderer.mainPass(s))},
                {"complexity", s.complexity},
                {"frames", frames},
                {"timings",
                 {{"bake_ms", bakeMs}, {"setup_ms", setupMs}, {"gpu_total_ms", gpuTotal}, {"total_wall_s", wall}}}};
            std::cout << j.dump(2) << "\n";
        } else {
            std::cout << fmt::format(
                "rendered {} frames of {} ({}x{}, {}x MSAA, environment: {}) -> {} on {} in {:.2f} s\n", s.frames,
                a->scene, s.width, s.height, renderer.effectiveMsaa(s.msaa), envSource, a->output, device->info().name,
                wall);
        }
        return gpuExitStatus(*device);
    };
}

}  // namespace heliograph::cli
