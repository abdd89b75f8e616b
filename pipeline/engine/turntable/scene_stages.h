// The scene-side stage kinds of a turntable run, adapting stages/import, stages/subdivide and
// stages/render to the engine:
//
//   Import       (scene file + every layer it composes, by content)   -> scene::Scene
//   Subdivide    (Scene, level, tangents?)  -> Scene whose smooth meshes are refined triangle
//                                               cages (scheme none), so the renderer only
//                                               triangulates them
//   RenderScene  (Scene, optional Environment, RenderSettings)        -> RenderedTurntable
//
// Import and Subdivide keep their output as a binary scene (scene_codec.h); RenderScene keeps
// PNG frames, the contact sheet and render.json (timings, camera, what the scene needed).
#pragma once

#include "formats/scene.h"
#include "pipeline/engine/stage.h"
#include "stages/render/turntable.h"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace heliograph::turntable {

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

class SubdivideStage final : public engine::Stage {
public:
    SubdivideStage(int level, bool tangents) : level_(level), tangents_(tangents) {}
    std::string name() const override { return "Subdivide"; }
    std::uint32_t version() const override { return 1; }
    std::vector<engine::PinSpec> inputPins() const override { return {engine::pin<scene::Scene>("scene")}; }
    const std::type_info& outputType() const override { return typeid(scene::Scene); }
    void describe(engine::KeyBuilder& key) const override;
    engine::Value run(const engine::Inputs& in, engine::StageContext& ctx) const override;
    bool persistent() const override { return true; }
    void save(const engine::Value& v, engine::ArtifactWriter& out, engine::StageContext&) const override;
    engine::Value load(const engine::ArtifactReader& in, engine::StageContext&) const override;

private:
    int level_;
    bool tangents_;
};

// A refined triangle mesh as a scheme-none cage (one triangle per face, vertex primvars, one
// GeomSubset per material range).
scene::Mesh triangleCage(const scene::Mesh& original, const scene::TriangleMesh& refined);

struct RenderedTurntable {
    std::vector<render::RenderedFrame> frames;  // empty when loaded from the cache (PNGs stay files)
    std::vector<std::uint8_t> contactSheet;     // RGBA8
    std::uint32_t sheetWidth = 0, sheetHeight = 0;
    nlohmann::json info;  // render.json: settings, camera, needs, timings, warnings
};

struct ContactSheetLayout {
    std::uint32_t columns = 6;
    std::uint32_t thumbWidth = 160;
};

class RenderSceneStage final : public engine::Stage {
public:
    // textureHashes: (path, content hash) of every external texture the scene reads.
    RenderSceneStage(render::RenderSettings settings, std::vector<std::pair<std::string, std::string>> textureHashes,
                     ContactSheetLayout sheet)
        : s_(std::move(settings)), textures_(std::move(textureHashes)), sheet_(sheet) {}
    std::string name() const override { return "RenderScene"; }
    std::uint32_t version() const override { return 1; }
    std::vector<engine::PinSpec> inputPins() const override {
        return {engine::pin<scene::Scene>("scene"), engine::pin<Environment>("environment", true)};
    }
    const std::type_info& outputType() const override { return typeid(RenderedTurntable); }
    void describe(engine::KeyBuilder& key) const override;
    engine::Value run(const engine::Inputs& in, engine::StageContext& ctx) const override;
    bool usesGpu() const override { return true; }
    bool persistent() const override { return true; }
    void save(const engine::Value& v, engine::ArtifactWriter& out, engine::StageContext&) const override;
    engine::Value load(const engine::ArtifactReader& in, engine::StageContext&) const override;

    const render::RenderSettings& settings() const { return s_; }

private:
    render::RenderSettings s_;
    std::vector<std::pair<std::string, std::string>> textures_;
    ContactSheetLayout sheet_;
};

// "frames/frame_0007.png"
std::string frameFileName(std::uint32_t index);

}  // namespace heliograph::turntable
