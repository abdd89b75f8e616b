// RenderThumbnails as an engine stage: (Scene, optional Environment) -> the asset's thumbnail and
// cards (thumbnail_render.h), kept as thumbnails/<name>.png and cards/<name>_<face>.png. Its key
// is RenderScene's for the same settings (lighting, tone mapping, display transform, textures)
// plus the asset name and sizes; Publish copies the pictures and writes <name>_thumbnail.usda.
#pragma once

#include "formats/colour/display_transform.h"
#include "pipeline/engine/stage.h"
#include "stages/render/render_scene_stage.h"

namespace heliograph::thumbnails {

struct ThumbnailSet {
    std::string name;
    std::string rootPrim;  // the prim the thumbnail layer's `over` targets
    bool zUp = false;
    std::vector<std::pair<std::string, std::vector<std::uint8_t>>> pngs;  // file -> PNG bytes
};

class RenderThumbnailsStage final : public engine::Stage {
public:
    // look: the RenderScene stage of the same scene (its settings, textures and display
    // transform are the thumbnails' too); name: the asset's name (the scene file's stem).
    RenderThumbnailsStage(std::shared_ptr<const render::RenderSceneStage> look, colour::DisplayTransform display,
                          std::string name)
        : look_(std::move(look)), display_(std::move(display)), name_(std::move(name)) {}
    std::string name() const override { return "RenderThumbnails"; }
    std::uint32_t version() const override { return 1; }
    std::vector<engine::PinSpec> inputPins() const override {
        return {engine::pin<scene::Scene>("scene"), engine::pin<Environment>("environment", true)};
    }
    const std::type_info& outputType() const override { return typeid(ThumbnailSet); }
    void describe(engine::KeyBuilder& key) const override;
    engine::Value run(const engine::Inputs& in, engine::StageContext& ctx) const override;
    bool usesGpu() const override { return true; }
    bool persistent() const override { return true; }
    void save(const engine::Value& v, engine::ArtifactWriter& out, engine::StageContext&) const override;
    engine::Value load(const engine::ArtifactReader& in, engine::StageContext&) const override;

private:
    std::shared_ptr<const render::RenderSceneStage> look_;
    colour::DisplayTransform display_;
    std::string name_;
};

// "thumbnails/<name>.png", "cards/<name>_XPos.png" (face "thumbnail" or a card face).
std::string pictureFile(const std::string& name, const std::string& face);

// What a RenderThumbnails entry delivers beside a turntable: its pictures and <name>_thumbnail.usda
// (card_views.h), the layer sublayering the asset at `assetPath` (relative to the layer).
std::vector<std::pair<std::string, std::vector<std::uint8_t>>> deliveredPictures(const engine::ArtifactReader& entry,
                                                                                  const std::string& assetPath);

}  // namespace heliograph::thumbnails
