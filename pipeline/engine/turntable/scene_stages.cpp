#include "pipeline/engine/turntable/scene_stages.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>

#include "formats/image/image_writers.h"
#include "pipeline/engine/turntable/scene_codec.h"
#include "stages/import/import_scene.h"
#include "stages/render/view_setup.h"
#include "stages/subdivide/refine.h"

namespace heliograph::turntable {
namespace fs = std::filesystem;
using engine::Value;
using nlohmann::json;

namespace {
constexpr int kSceneFormat = 2;   // scene_codec.cpp's magic
constexpr int kRenderFormat = 1;  // frames/*.png + contact_sheet.png + render.json

json vec3(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

// Every RenderSettings field is part of RenderScene's key: this fails to compile when the
// renderer adds one, until settingsJson names it.
constexpr std::size_t kRenderSettingsSizeChecked = 160;  // x86-64 libstdc++
static_assert(sizeof(render::RenderSettings) == kRenderSettingsSizeChecked,
              "RenderSettings changed: add the new field to settingsJson, then update the size");

json settingsJson(const render::RenderSettings& s) {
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

json needsJson(const render::RenderPlan& p) {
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

void addTexturePath(std::vector<std::string>& out, const scene::TextureRef& t) {
    if (!t.path.empty() && t.bytes.empty() && std::find(out.begin(), out.end(), t.path) == out.end())
        out.push_back(t.path);
}
}  // namespace

std::string frameFileName(std::uint32_t index) { return fmt::format("frames/frame_{:04d}.png", index); }

// --- Import -------------------------------------------------------------------------------------

void ImportStage::describe(engine::KeyBuilder& key) const {
    key.add("file", path_.filename().string());
    for (const auto& [rel, hash] : layers_) key.add("layer:" + rel, hash);
    key.add("format", kSceneFormat);
}

Value ImportStage::run(const engine::Inputs&, engine::StageContext&) const {
    return Value::make<scene::Scene>(import::importScene(path_));
}

void ImportStage::save(const Value& v, engine::ArtifactWriter& out, engine::StageContext&) const {
    out.write("scene.bin", encodeScene(*v.get<scene::Scene>()));
}

Value ImportStage::load(const engine::ArtifactReader& in, engine::StageContext&) const {
    return Value::make<scene::Scene>(decodeScene(in.read("scene.bin")));
}

json ImportStage::summarize(const Value& v) const { return sceneFacts(*v.get<scene::Scene>()); }

json sceneFacts(const scene::Scene& s) {
    json facts;
    json subdivide = json::array();
    for (const auto& m : s.meshes)
        if (m.subdivision.scheme != scene::SubdivisionScheme::None && !m.faceVertexCounts.empty())
            subdivide.push_back(m.name);
    facts["meshes"] = s.meshes.size();
    facts["subdivide"] = subdivide;
    render::RenderSettings noKey;
    noKey.keyLight = false;
    facts["needs"] = needsJson(render::needs(s, noKey));
    std::vector<std::string> textures;
    for (const auto& m : s.materials)
        for (const auto* t : {&m.baseColorTexture, &m.metallicTexture, &m.roughnessTexture, &m.normalTexture,
                              &m.occlusionTexture, &m.emissiveTexture})
            addTexturePath(textures, *t);
    facts["textures"] = textures;
    facts["up_axis"] = s.upAxis == scene::UpAxis::Z ? "Z" : "Y";
    facts["dome"] = nullptr;
    for (const auto& l : s.lights) {
        if (l.type != scene::LightType::Dome) continue;
        glm::dmat3 r(l.worldTransform);
        for (int c = 0; c < 3; ++c) r[c] = glm::length(r[c]) > 0 ? glm::normalize(r[c]) : r[c];
        json rot = json::array();
        for (int row = 0; row < 3; ++row)
            for (int col = 0; col < 3; ++col) rot.push_back(r[col][row]);
        facts["dome"] = {{"name", l.name},
                         {"file", l.textureFile},
                         {"intensity", l.intensity},
                         {"exposure", l.exposure},
                         {"color", {l.color.x, l.color.y, l.color.z}},
                         {"rotation", rot},
                         {"format", l.textureFormat}};
        break;
    }
    facts["warnings"] = s.warnings;
    return facts;
}

// --- Subdivide ----------------------------------------------------------------------------------

void SubdivideStage::describe(engine::KeyBuilder& key) const {
    key.add("level", level_).add("tangents", tangents_).add("format", kSceneFormat);
}

scene::Mesh triangleCage(const scene::Mesh& original, const scene::TriangleMesh& t) {
    scene::Mesh m;
    m.name = original.name;
    m.points = t.positions;
    m.faceVertexCounts.assign(t.indices.size() / 3, 3);
    m.faceVertexIndices.assign(t.indices.begin(), t.indices.end());
    m.normals.values = t.normals;
    m.st.values = t.uvs;
    m.tangents.values = t.tangents;
    if (!t.colors.empty()) {
        for (const auto& c : t.colors) {
            m.displayColor.values.emplace_back(c.x, c.y, c.z);
            m.displayOpacity.values.push_back(c.w);
        }
    }
    m.doubleSided = t.doubleSided;
    m.subdivision.scheme = scene::SubdivisionScheme::None;
    m.material = original.material;
    for (const auto& r : t.ranges) {
        scene::GeomSubset g;
        g.name = fmt::format("range{}", m.subsets.size());
        g.material = r.material;
        for (std::uint32_t f = r.firstIndex / 3; f < (r.firstIndex + r.indexCount) / 3; ++f)
            g.faceIndices.push_back(int(f));
        m.subsets.push_back(std::move(g));
    }
    return m;
}

Value SubdivideStage::run(const engine::Inputs& in, engine::StageContext& ctx) const {
    scene::Scene s = *in.get<scene::Scene>(0);
    for (auto& mesh : s.meshes) {
        if (mesh.subdivision.scheme == scene::SubdivisionScheme::None || mesh.faceVertexCounts.empty()) continue;
        std::vector<std::string> warnings;
        subdivide::RefineOptions o;
        o.wantTangents = tangents_;
        o.source = s.sourcePath;
        o.warnings = &warnings;
        scene::TriangleMesh t = subdivide::refineMesh(mesh, level_, o);
        for (const auto& w : warnings) ctx.warn(w);
        mesh = triangleCage(mesh, t);
    }
    return Value::make<scene::Scene>(std::move(s));
}

void SubdivideStage::save(const Value& v, engine::ArtifactWriter& out, engine::StageContext&) const {
    out.write("scene.bin", encodeScene(*v.get<scene::Scene>()));
}

Value SubdivideStage::load(const engine::ArtifactReader& in, engine::StageContext&) const {
    return Value::make<scene::Scene>(decodeScene(in.read("scene.bin")));
}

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
    auto renderer = ctx.gpu->service<render::TurntableRenderer>(
        [&] { return std::make_shared<render::TurntableRenderer>(ctx.gpu->device(), ctx.gpu->pool()); });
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
    out.contactSheet = render::contactSheet(out.frames, columns, sheet_.thumbWidth);
    out.sheetWidth = columns * sheet_.thumbWidth;
    out.sheetHeight = render::contactSheetHeight(out.frames, columns, sheet_.thumbWidth);

    auto sphere = render::sceneSphere(*scene);
    auto camera = render::chooseCamera(*scene, s_, sphere);
    json eyeToWorld = json::array();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) eyeToWorld.push_back(camera.eyeToWorld[c][r]);  // column-major
    out.info = {{"settings", settingsJson(s_)},
                {"environment", env != nullptr},
                {"needs", needsJson(render::needs(*scene, s_))},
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

}  // namespace heliograph::turntable
