// RenderScene as an engine stage: (Scene, optional Environment, RenderSettings) -> a turntable,
// kept in the cache as PNG frames, the contact sheet and render.json (settings, camera, what the
// scene needed, timings, warnings). It calls the renderer through its public entry points only.
#pragma once

#include "formats/scene.h"
#include "pipeline/engine/stage.h"
#include "stages/render/turntable.h"

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace heliograph::render {

struct RenderedTurntable {
    std::vector<RenderedFrame> frames;      // empty when loaded from the cache (PNGs stay files)
    std::vector<std::uint8_t> contactSheet;  // RGBA8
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
    RenderSceneStage(RenderSettings settings, std::vector<std::pair<std::string, std::string>> textureHashes,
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

    const RenderSettings& settings() const { return s_; }

private:
    RenderSettings s_;
    std::vector<std::pair<std::string, std::string>> textures_;
    ContactSheetLayout sheet_;
};

// "frames/frame_0007.png"
std::string frameFileName(std::uint32_t index);

}  // namespace heliograph::render
