#include "stages/import/import_stage.h"

#include "formats/scene_codec.h"
#include "pipeline/engine/field_json.h"
#include "stages/import/import_scene.h"
#include "stages/import/scene_facts.h"

namespace heliograph::import {
using engine::Value;
using nlohmann::json;

namespace {
constexpr int kSceneFormat = scene::kSceneCodecVersion;
}  // namespace

void ImportStage::describe(engine::KeyBuilder& key) const {
    key.add("file", path_.filename().string());
    for (const auto& [rel, hash] : layers_) key.add("layer:" + rel, hash);
    for (const auto& [set, selection] : options_.variantSelections) key.add("variant:" + set, selection);
    for (const auto& [set, names] : options_.variantFallbacks) {
        std::string joined;
        for (const auto& n : names) joined += (joined.empty() ? "" : ",") + n;
        key.add("variant-fallback:" + set, joined);
    }
    if (!options_.sessionLayer.empty()) key.add("session-layer", options_.sessionLayer);
    // The roots decide only what is refused, but a scene imported once with a wide root must
    // not come back from the cache under a narrow one. Keyed relative to the scene's directory
    // (a moved asset tree keeps its keys), and not at all for the default root.
    const auto sceneDir = std::filesystem::absolute(path_).lexically_normal().parent_path();
    const bool defaultRoot = options_.assetRoots.empty() ||
        (options_.assetRoots.size() == 1 &&
         std::filesystem::absolute(options_.assetRoots[0]).lexically_normal() == sceneDir);
    if (!defaultRoot)
        for (const auto& r : options_.assetRoots)
            key.add("asset-root", std::filesystem::absolute(r).lexically_normal().lexically_relative(sceneDir).generic_string());
    if (options_.allowOutsideRoot) key.add("allow-outside-root", 1);
    key.add("format", kSceneFormat);
}

Value ImportStage::run(const engine::Inputs&, engine::StageContext&) const {
    return Value::make<scene::Scene>(importScene(path_, options_));
}

void ImportStage::save(const Value& v, engine::ArtifactWriter& out, engine::StageContext&) const {
    out.write("scene.bin", scene::encodeScene(*v.get<scene::Scene>()));
}

Value ImportStage::load(const engine::ArtifactReader& in, engine::StageContext&) const {
    return Value::make<scene::Scene>(scene::decodeScene(in.read("scene.bin")));
}

json ImportStage::summarize(const Value& v) const { return fieldlist::toJson(sceneFacts(*v.get<scene::Scene>())); }

SceneFacts factsFromSummary(const json& summary) { return fieldlist::fromJson<SceneFacts>(summary, "summary"); }

}  // namespace heliograph::import
