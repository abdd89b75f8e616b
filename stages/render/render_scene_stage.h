// RenderScene as an engine stage: (Scene, optional Environment, RenderSettings) -> a turntable,
// kept in the cache as its frames (PNG, optionally linear EXR), the contact sheet and
// render.json (settings, camera, what the scene needed, per-frame timings, warnings). Frames are
// encoded into the cache entry while the next one renders, and only thumbnails are held, so
// memory does not grow with the frame count. It calls the renderer through its public entry
// points only.
#pragma once

#include "formats/colour/display_transform.h"
#include "formats/scene.h"
#include "pipeline/engine/stage.h"
#include "stages/render/turntable.h"

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace heliograph::render {

struct RenderedTurntable {
    nlohmann::json info;  // render.json
};

// The contact sheet: frames left to right, top down, as thumbnails.
struct ContactSheetLayout {
    std::uint32_t columns = 0;     // 0: ceil(sqrt(frames))
    std::uint32_t thumbWidth = 0;  // 0: the frame width, at most 256
};

// How frames are named: usdrecord's frame format string, `pattern` with its run of '#' replaced
// by the frame number zero padded to (at least) the run's length, numbered from `first`: the
// default frame.####.png from 1 gives frame.0001.png, frame.0002.png, ...
struct FrameFiles {
    std::string pattern = "frame.####.png";
    std::uint32_t first = 1;
    bool exr = false;  // also the linear frame, the same name ending in .exr

    std::string png(std::uint32_t index) const;  // frame `index` (0-based) of the turntable
    std::string exrName(std::uint32_t index) const;
};

class RenderSceneStage final : public engine::Stage {
public:
    // textureHashes: (path, content hash) of every external texture the scene reads.
    RenderSceneStage(RenderSettings settings, std::vector<std::pair<std::string, std::string>> textureHashes,
                     ContactSheetLayout sheet, FrameFiles files)
        : s_(std::move(settings)), textures_(std::move(textureHashes)), sheet_(sheet), files_(std::move(files)) {}
    std::string name() const override { return "RenderScene"; }
    std::uint32_t version() const override { return 2; }  // 2: frames named by FrameFiles, streamed
    std::vector<engine::PinSpec> inputPins() const override {
        return {engine::pin<scene::Scene>("scene"), engine::pin<Environment>("environment", true)};
    }
    const std::type_info& outputType() const override { return typeid(RenderedTurntable); }
    void describe(engine::KeyBuilder& key) const override;
    engine::Value run(const engine::Inputs& in, engine::StageContext& ctx) const override;
    bool usesGpu() const override { return true; }
    bool persistent() const override { return true; }
    engine::Value load(const engine::ArtifactReader& in, engine::StageContext&) const override;

    const RenderSettings& settings() const { return s_; }
    const FrameFiles& files() const { return files_; }
    // The display transform, and the config textures are converted with (formats/colour). A
    // config file's display/view runs on the CPU over the linear frames; the built-in one is the
    // display pass's tone curve (s_.tonemap) and adds nothing to the key.
    void setDisplay(colour::DisplayTransform display) { display_ = std::move(display); }
    const colour::DisplayTransform& display() const { return display_; }

private:
    RenderSettings s_;
    std::vector<std::pair<std::string, std::string>> textures_;
    ContactSheetLayout sheet_;
    FrameFiles files_;
    colour::DisplayTransform display_;
};

// The files of a rendered turntable's cache entry that make its output: every frame (and EXR)
// render.json lists, then contact_sheet.png.
std::vector<std::string> turntableFiles(const nlohmann::json& renderInfo);

}  // namespace heliograph::render
