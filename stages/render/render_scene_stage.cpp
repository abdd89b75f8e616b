#include "stages/render/render_scene_stage.h"

#include "formats/image/image_writers.h"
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

// Every RenderSettings field is part of RenderScene's key: this fails to compile when the
// renderer adds one, until settingsJson names it.
constexpr std::size_t kRenderSettingsSizeChecked = 160;  // x86-64 libstdc++
static_assert(sizeof(RenderSettings) == kRenderSettingsSizeChecked,
              "RenderSettings changed: add the new field to settingsJson, then update the size");

json settingsJson(const RenderSettings& s) {
    return {{"width", s.width},
            {"height", s.height},
            {"frames", s.frames},
            {"camera", s.camera},
            {"spin", int(s.spin)},
            {"background", int(s.background)},
            {"background_color", vec3(s.backgroundColor)},
            {"tonemap", int(s.tonemap)},
            {"exposure", s.exposure},
            {"msaa", s.msaa},
            {"complexity", s.complexity},
            {"key_light", s.keyLight},
            {"shadows", s.shadows},
            {"ambient", vec3(s.ambient)},
            {"key_light_intensity", s.keyLightIntensity},
            {"environment_rotation",
             {s.environmentRotation[0][0], s.environmentRotation[0][1], s.environmentRotation[0][2],
              s.environmentRotation[1][0], s.environmentRotation[1][1], s.environmentRotation[1][2],
              s.environmentRotation[2][0], s.environmentRotation[2][1], s.environmentRotation[2][2]}},
            {"environment_tint", vec3(s.environmentTint)},
            {"shadow_map_size", s.shadowMapSize},
            {"energy_compensation", s.energyCompensation},
            {"coarse_shadow_casters", s.coarseShadowCasters},
            {"visibility_buffer", s.visibilityBuffer}};
}

json needsJson(const RenderPlan& p) {
    return {{"textures", p.textures},
            {"normal_maps", p.normalMaps},
            {"direct_lights", p.directLights},
            {"shadow_pass", p.shadowPass},
            {"irradiance", p.irradiance},
            {"prefiltered", p.prefiltered},
            {"environment_background", p.environmentBackground},
            {"blending", p.blending},
            {"meshes", p.meshes},
            {"draws", p.draws}};
}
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
                {"needs", needsJson(needs(*scene, s_))},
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
