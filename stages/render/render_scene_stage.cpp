#include "stages/render/render_scene_stage.h"

#include "formats/colour/texture_spaces.h"
#include "formats/image/image_writers.h"
#include "pipeline/engine/field_json.h"
#include "stages/render/render_fields.h"
#include "stages/render/view_setup.h"

#include "pipeline/core/background_tasks.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <memory>

namespace heliograph::render {
namespace fs = std::filesystem;
using engine::Value;
using nlohmann::json;

namespace {
constexpr int kRenderFormat = 2;  // FrameFiles-named frames + contact_sheet.png + render.json

json vec3(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

// RenderScene's key and render.json's "settings": every RenderSettings field, from its one list.
json settingsJson(const RenderSettings& s) { return fieldlist::toJson(s); }
// The pattern with its run of '#' replaced by `number`, zero padded to the run's length (a
// pattern without '#' gets "_####" before its extension).
std::string expand(const std::string& pattern, std::uint32_t number) {
    std::size_t at = pattern.find('#');
    if (at == std::string::npos) {
        fs::path p(pattern);
        return expand((p.parent_path() / (p.stem().string() + "_####" + p.extension().string())).string(), number);
    }
    std::size_t end = pattern.find_first_not_of('#', at);
    if (end == std::string::npos) end = pattern.size();
    return pattern.substr(0, at) + fmt::format("{:0{}d}", number, end - at) + pattern.substr(end);
}

json cameraJson(const BaseCamera& camera) {
    json eyeToWorld = json::array();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) eyeToWorld.push_back(camera.eyeToWorld[c][r]);  // column-major
    return {{"eye_to_world_column_major", eyeToWorld}, {"vertical_fov", camera.verticalFov},
            {"near", camera.nearClip},                 {"far", camera.farClip},
            {"from_scene", camera.fromScene},          {"name", camera.name}};
}
}  // namespace

std::string FrameFiles::png(std::uint32_t index) const { return expand(pattern, first + index); }

std::string FrameFiles::exrName(std::uint32_t index) const {
    return fs::path(png(index)).replace_extension(".exr").string();
}

std::vector<std::string> turntableFiles(const json& info) {
    std::vector<std::string> files;
    for (const auto& f : info.at("frames")) {
        files.push_back(f.at("file").get<std::string>());
        if (f.contains("exr")) files.push_back(f["exr"].get<std::string>());
    }
    files.push_back("contact_sheet.png");
    return files;
}

void RenderSceneStage::describe(engine::KeyBuilder& key) const {
    key.add("settings", settingsJson(s_).dump());
    for (const auto& [path, hash] : textures_) key.add("texture:" + path, hash);
    key.add("sheet_columns", sheet_.columns).add("sheet_thumb_width", sheet_.thumbWidth);
    key.add("frame_pattern", files_.pattern).add("first_frame", files_.first).add("exr", files_.exr);
    if (!display_.builtin()) key.add("display", display_.key);
    key.addSpirvPrefix("render/");
    key.add("format", kRenderFormat);
}

Value RenderSceneStage::run(const engine::Inputs& in, engine::StageContext& ctx) const {
    if (!ctx.output) throw std::logic_error("RenderScene writes its frames into its cache entry");
    engine::ArtifactWriter& out = *ctx.output;
    auto scene = in.get<scene::Scene>(0);
    auto env = in.get<Environment>(1);
    if (colour::declaresColourSpace(*scene)) {  // textures into the rendering space
        auto converted = std::make_shared<scene::Scene>(*scene);
        for (const auto& w : colour::resolveTextureSpaces(*converted, display_.config).warnings) ctx.warn(w);
        scene = converted;
    }
    auto renderer = ctx.gpu->service<TurntableRenderer>(
        [&] { return std::make_shared<TurntableRenderer>(ctx.gpu->device(), ctx.gpu->pool()); });
    auto start = std::chrono::steady_clock::now();
    renderer->setScene(*scene, s_);
    const double setupMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    for (const auto& w : renderer->warnings()) ctx.warn(w);

    const std::uint32_t columns = sheet_.columns ? std::min(sheet_.columns, std::max(1u, s_.frames))
                                                 : std::uint32_t(std::ceil(std::sqrt(double(s_.frames))));
    const std::uint32_t thumbWidth = sheet_.thumbWidth ? sheet_.thumbWidth : std::min(256u, s_.width);
    std::vector<RenderedFrame> thumbs(s_.frames);
    json frames = json::array();
    {
        // Frame i is encoded while frame i + 1 renders: at most two frames are held.
        BackgroundTasks writes(2);
        for (std::uint32_t i = 0; i < s_.frames; ++i) {
            // A config file's display/view needs the linear pixels, as the EXRs do.
            auto f = std::make_shared<RenderedFrame>(
                renderer->renderFrame(i, s_, env, /*keepLinear=*/files_.exr || !display_.builtin()));
            if (!display_.builtin())
                f->srgba8 = colour::encodeDisplay(f->linearRgba.data(), std::size_t(f->width) * f->height, s_.exposure,
                                                  display_);
            const std::string png = files_.png(i), exr = files_.exr ? files_.exrName(i) : "";
            if (fs::path(png).has_parent_path()) fs::create_directories(out.dir() / fs::path(png).parent_path());
            writes.submit([&, f, i, png, exr] {
                image::writePng(out.dir() / png, f->srgba8, int(f->width), int(f->height), 4);
                if (!exr.empty()) {
                    image::FloatImage img{int(f->width), int(f->height), 4, std::move(f->linearRgba)};
                    image::writeExr(out.dir() / exr, img);
                }
                RenderedFrame& thumb = thumbs[i];  // a thumbnail only: the frames stay files
                thumb.index = f->index;
                thumb.srgba8 = contactSheet({*f}, 1, thumbWidth);
                thumb.width = thumbWidth;
                thumb.height = contactSheetHeight({*f}, 1, thumbWidth);
            });
            json j = {{"frame", files_.first + i}, {"file", png}, {"gpu_ms", f->gpuMs}, {"wall_ms", f->wallMs}};
            if (!exr.empty()) j["exr"] = exr;
            frames.push_back(std::move(j));
            ctx.step({i + 1, s_.frames, f->gpuMs});
        }
        writes.wait();
    }
    for (const auto& f : frames) {
        out.adopt(f["file"].get<std::string>());
        if (f.contains("exr")) out.adopt(f["exr"].get<std::string>());
    }
    image::writePng(out.dir() / "contact_sheet.png", contactSheet(thumbs, columns, thumbWidth),
                    int(columns * thumbWidth), int(contactSheetHeight(thumbs, columns, thumbWidth)), 4);
    out.adopt("contact_sheet.png");

    const SceneSphere sphere = sceneSphere(*scene);
    RenderedTurntable t;
    t.info = {{"settings", settingsJson(s_)},
              {"environment", env != nullptr},
              {"needs", fieldlist::toJson(needs(*scene, s_))},
              {"camera", cameraJson(chooseCamera(*scene, s_, sphere))},
              {"pivot", vec3(sphere.center)},
              {"radius", sphere.radius},
              {"up_axis", scene->upAxis == scene::UpAxis::Z ? "Z" : "Y"},
              {"frames", frames},
              {"display",
               {{"config", display_.builtin() ? "builtin" : display_.config.string()},
                {"display", display_.display},
                {"view", display_.view}}},
              {"msaa", renderer->effectiveMsaa(s_.msaa)},
              {"main_pass", render::describe(renderer->mainPass(s_))},
              {"setup_ms", setupMs},
              {"device", ctx.gpu->device()->info().name},
              {"warnings", renderer->warnings()}};
    out.write("render.json", t.info.dump(1) + "\n");
    return Value::make<RenderedTurntable>(std::move(t));
}

Value RenderSceneStage::load(const engine::ArtifactReader& in, engine::StageContext&) const {
    // Consumers take the frames through an artifact pin; the value keeps only the description.
    RenderedTurntable t;
    t.info = json::parse(in.readText("render.json"));
    return Value::make<RenderedTurntable>(std::move(t));
}

}  // namespace heliograph::render
