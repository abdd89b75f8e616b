#include "stages/render/render_scene_stage.h"

#include "formats/image/image_writers.h"
#include "pipeline/engine/field_json.h"
#include "stages/render/render_fields.h"
#include "stages/render/view_setup.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <chrono>

namespace heliograph::render {
namespace fs = std::filesystem;
using engine::Value;
using nlohmann::json;

namespace {
constexpr int kRenderFormat = 1;  // frames/*.png + contact_sheet.png + render.json

json vec3(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

// RenderScene's key and render.json's "settings": every RenderSettings field, from its one list.
json settingsJson(const RenderSettings& s) { return fieldlist::toJson(s); }
}  // namespace

std::string frameFileName(std::uint32_t index) { return fmt::format("frames/frame_{:04d}.png", index); }

// --- RenderScene --------------------------------------------------------------------------------

void RenderSceneStage::describe(engine::KeyBuilder& key) const {
    key.add("settings", settingsJson(s_).dump());
    for (const auto& [path, hash] : textures_) key.add("texture:" + path, hash);
    key.add("sheet_columns", sheet_.columns).add("sheet_thumb_width", sheet_.thumbWidth);
    key.addSpirvPrefix("render/");
    key.add("format", kRenderFormat);
}

Value RenderSceneStage::run(const engine::Inputs& in, engine::StageContext& ctx) const {
    auto scene = in.get<scene::Scene>(0);
    auto env = in.get<Environment>(1);
    auto renderer = ctx.gpu->service<TurntableRenderer>(
        [&] { return std::make_shared<TurntableRenderer>(ctx.gpu->device(), ctx.gpu->pool()); });
    auto start = std::chrono::steady_clock::now();
    renderer->setScene(*scene, s_);
    double setupMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    RenderedTurntable out;
    json frames = json::array();
    for (std::uint32_t i = 0; i < s_.frames; ++i) {
        out.frames.push_back(renderer->renderFrame(i, s_, env, /*keepLinear=*/false));  // PNGs are what is kept
        frames.push_back(
            {{"file", frameFileName(i)}, {"gpu_ms", out.frames.back().gpuMs}, {"wall_ms", out.frames.back().wallMs}});
    }
    for (const auto& w : renderer->warnings()) ctx.warn(w);
    std::uint32_t columns = std::min<std::uint32_t>(sheet_.columns, std::max<std::uint32_t>(1, s_.frames));
    out.contactSheet = contactSheet(out.frames, columns, sheet_.thumbWidth);
    out.sheetWidth = columns * sheet_.thumbWidth;
    out.sheetHeight = contactSheetHeight(out.frames, columns, sheet_.thumbWidth);

    auto sphere = sceneSphere(*scene);
    auto camera = chooseCamera(*scene, s_, sphere);
    json eyeToWorld = json::array();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) eyeToWorld.push_back(camera.eyeToWorld[c][r]);  // column-major
    out.info = {{"settings", settingsJson(s_)},
                {"environment", env != nullptr},
                {"needs", fieldlist::toJson(needs(*scene, s_))},
                {"camera",
                 {{"eye_to_world_column_major", eyeToWorld},
                  {"vertical_fov", camera.verticalFov},
                  {"near", camera.nearClip},
                  {"far", camera.farClip},
                  {"from_scene", camera.fromScene},
                  {"name", camera.name}}},
                {"pivot", vec3(sphere.center)},
                {"radius", sphere.radius},
                {"up_axis", scene->upAxis == scene::UpAxis::Z ? "Z" : "Y"},
                {"frames", frames},
                {"setup_ms", setupMs},
                {"device", ctx.gpu->device()->info().name},
                {"warnings", renderer->warnings()}};
    return Value::make<RenderedTurntable>(std::move(out));
}

void RenderSceneStage::save(const Value& v, engine::ArtifactWriter& out, engine::StageContext&) const {
    auto t = v.get<RenderedTurntable>();
    fs::create_directories(out.dir() / "frames");
    // PNG encoding is most of this stage's CPU time after the GPU work (~60 ms a 1024^2 frame):
    // the frames are independent, so they are encoded side by side, then adopted in order.
    tbb::parallel_for(std::size_t(0), t->frames.size(), [&](std::size_t i) {
        const auto& f = t->frames[i];
        image::writePng(out.dir() / frameFileName(f.index), f.srgba8, int(f.width), int(f.height), 4);
    });
    for (const auto& f : t->frames) out.adopt(frameFileName(f.index));
    image::writePng(out.dir() / "contact_sheet.png", t->contactSheet, int(t->sheetWidth), int(t->sheetHeight), 4);
    out.adopt("contact_sheet.png");
    out.write("render.json", t->info.dump(1) + "\n");
}

Value RenderSceneStage::load(const engine::ArtifactReader& in, engine::StageContext&) const {
    // Consumers take the PNGs through an artifact pin; the value keeps only the description.
    RenderedTurntable t;
    t.info = json::parse(in.readText("render.json"));
    return Value::make<RenderedTurntable>(std::move(t));
}

}  // namespace heliograph::render
