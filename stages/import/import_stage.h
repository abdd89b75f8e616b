// Import as an engine stage: the scene file and every layer it composes, by content, into the
// neutral scene model, kept in the cache as a binary scene (formats/scene_codec.h). Its summary
// is the scene's SceneFacts (scene_facts.h), which a planner reads without loading the scene.
#pragma once

#include "formats/scene.h"
#include "pipeline/engine/stage.h"
#include "stages/import/import_scene.h"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace heliograph::import {

class ImportStage final : public engine::Stage {
public:
    // path: the scene file. layers: (path relative to the scene's directory, content hash) of
    // the scene file itself and every layer it composes (sublayers, references, payloads,
    // glTF buffers): composition depends on their names and their bytes; a session layer's
    // closure is among them, named "session:" + its path. options: variant selections and
    // fallbacks, the session layer and the asset root, all part of the key.
    ImportStage(std::filesystem::path path, std::vector<std::pair<std::string, std::string>> layers,
                ImportOptions options = {})
        : path_(std::move(path)), layers_(std::move(layers)), options_(std::move(options)) {}
    std::string name() const override { return "Import"; }
    std::uint32_t version() const override { return 6; }  // 2: typed SceneFacts; 3: MaterialX layers; 4: primvar readers, texture fallbacks; 5: SceneFacts with metersPerUnit, contentHash; 6: specular workflow's own F0
    const std::type_info& outputType() const override { return typeid(scene::Scene); }
    void describe(engine::KeyBuilder& key) const override;
    engine::Value run(const engine::Inputs&, engine::StageContext& ctx) const override;
    bool persistent() const override { return true; }
    void save(const engine::Value& v, engine::ArtifactWriter& out, engine::StageContext&) const override;
    engine::Value load(const engine::ArtifactReader& in, engine::StageContext&) const override;
    // toJson(sceneFacts(scene)); read it back with factsFromSummary.
    nlohmann::json summarize(const engine::Value& v) const override;

private:
    std::filesystem::path path_;
    std::vector<std::pair<std::string, std::string>> layers_;
    ImportOptions options_;
};

struct SceneFacts;
// The inverse of summarize (throws std::runtime_error for a summary of another shape).
SceneFacts factsFromSummary(const nlohmann::json& summary);

}  // namespace heliograph::import
