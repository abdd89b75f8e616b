// Import as an engine stage: the scene file and every layer it composes, by content, into the
// neutral scene model, kept in the cache as a binary scene (formats/scene_codec.h). Its summary
// is the facts a planner decides with (sceneFacts), read back without loading the scene.
#pragma once

#include "formats/scene.h"
#include "pipeline/engine/stage.h"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace heliograph::import {

class ImportStage final : public engine::Stage {
public:
    // path: the scene file. layers: (path relative to the scene's directory, content hash) of
    // the scene file itself and every layer it composes (sublayers, references, payloads,
    // glTF buffers): composition depends on their names and their bytes.
    ImportStage(std::filesystem::path path, std::vector<std::pair<std::string, std::string>> layers)
        : path_(std::move(path)), layers_(std::move(layers)) {}
    std::string name() const override { return "Import"; }
    std::uint32_t version() const override { return 1; }
    const std::type_info& outputType() const override { return typeid(scene::Scene); }
    void describe(engine::KeyBuilder& key) const override;
    engine::Value run(const engine::Inputs&, engine::StageContext& ctx) const override;
    bool persistent() const override { return true; }
    void save(const engine::Value& v, engine::ArtifactWriter& out, engine::StageContext&) const override;
    engine::Value load(const engine::ArtifactReader& in, engine::StageContext&) const override;
    // The facts the planner decides with (see sceneFacts).
    nlohmann::json summarize(const engine::Value& v) const override;

private:
    std::filesystem::path path_;
    std::vector<std::pair<std::string, std::string>> layers_;
};

// What the planner needs to know about an imported scene, without loading it:
//  subdivide: names of meshes whose scheme is not none; dome: the first DomeLight's texture
//  (absolute path), intensity, exposure, colour, rotation (3x3, row-major); needs: the renderer's
//  needs() with no key light (textures, normalMaps, directLights, shadowPass, irradiance);
//  textures: every external texture path; up_axis; warnings.
nlohmann::json sceneFacts(const scene::Scene& scene);

}  // namespace heliograph::import
