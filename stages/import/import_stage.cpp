#include "stages/import/import_stage.h"

#include "formats/scene_codec.h"
#include "stages/import/import_scene.h"
#include "stages/render/turntable.h"

#include <algorithm>

namespace heliograph::import {
using engine::Value;
using nlohmann::json;

namespace {
constexpr int kSceneFormat = scene::kSceneCodecVersion;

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

void ImportStage::describe(engine::KeyBuilder& key) const {
    key.add("file", path_.filename().string());
    for (const auto& [rel, hash] : layers_) key.add("layer:" + rel, hash);
    key.add("format", kSceneFormat);
}

Value ImportStage::run(const engine::Inputs&, engine::StageContext&) const {
    return Value::make<scene::Scene>(importScene(path_));
}

void ImportStage::save(const Value& v, engine::ArtifactWriter& out, engine::StageContext&) const {
    out.write("scene.bin", scene::encodeScene(*v.get<scene::Scene>()));
}

Value ImportStage::load(const engine::ArtifactReader& in, engine::StageContext&) const {
    return Value::make<scene::Scene>(scene::decodeScene(in.read("scene.bin")));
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

}  // namespace heliograph::import
