// Publish: one scene's turntable into OUT/<stem>/:
//   frames/frame_####.png, contact_sheet.png      (copied from the RenderScene artifact)
//   turntable.mp4 | .webm | .gif                  (copied from the EncodeVideo artifact, if any)
//   thumbnails/<name>.png, cards/<name>_*.png,    (from the RenderThumbnails artifact, if any,
//   <name>_thumbnail.usda                          and the layer pointing USD tools at them)
//   ibl/                                          (the products as `bake` writes them, and the
//                                                  DomeLight's lat-long radiance.exr)
//   turntable.usda, lighting.usda                 (layers.h)
//   asset.usda, textures/                         (a glTF scene, from the Import artifact: the
//                                                  layer turntable.usda references; asset_layer.h)
//   publish.json                                  (the key it was published for, every file's
//                                                  size, mtime and hash; kind "published turntable")
// The directory is built under a temporary name and renamed into place, so OUT/<stem>/ is
// always a whole publish. upToDate(key) reads publish.json: a no-op run publishes nothing.
#pragma once

#include "pipeline/core/fields.h"
#include "pipeline/engine/stage.h"

#include <glm/glm.hpp>

#include <array>
#include <filesystem>
#include <string>

namespace heliograph::publish {

struct PublishParams {
    std::filesystem::path outDir;  // OUT; the layer paths below are relative to OUT/<stem>/
    std::string stem;
    std::string assetPath;  // the scene file, relative to OUT/<stem>/ (with a "scene" input: asset.usda)
    std::string sceneHash;
    std::uint32_t frames = 1;
    std::uint32_t firstFrame = 1;  // the first frame's number and time code
    double framesPerSecond = 24.0;
    // Lighting, as resolved for this scene.
    std::string environment;  // source name; empty: constant ambient
    std::string sourceHash;
    float intensity = 1.0f;
    glm::vec3 color{1.0f};
    std::array<double, 9> rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};
    glm::vec3 ambient{0.03f};
    bool sceneDome = false;      // the light is the asset's own DomeLight (none is added)
    double metersPerUnit = 0.01;  // the source's, for turntable.usda
};

// NotKeyed: where the scene is published is not what is published.
template <typename V>
void fields(V& v, PublishParams& p) {
    v("out_dir", p.outDir, fieldlist::NotKeyed{});
    v("stem", p.stem);
    v("asset_path", p.assetPath);
    v("scene_hash", p.sceneHash);
    v("frames", p.frames);
    v("first_frame", p.firstFrame);
    v("fps", p.framesPerSecond);
    v("environment", p.environment);
    v("source_hash", p.sourceHash);
    v("intensity", p.intensity);
    v("color", p.color);
    v("rotation", p.rotation);
    v("ambient", p.ambient);
    v("scene_dome", p.sceneDome);
    v("meters_per_unit", p.metersPerUnit);
}

class PublishStage final : public engine::Stage {
public:
    explicit PublishStage(PublishParams p) : p_(std::move(p)) {}
    std::string name() const override { return "Publish"; }
    std::uint32_t version() const override { return 2; }  // 2: asset.usda for glTF scenes
    std::vector<engine::PinSpec> inputPins() const override {
        return {engine::artifactPin("render"), engine::artifactPin("environment", true),
                engine::artifactPin("brdf_lut", true), engine::artifactPin("video", true),
                engine::artifactPin("thumbnails", true),
                engine::artifactPin("scene", true)};
    }
    const std::type_info& outputType() const override { return typeid(nlohmann::json); }
    void describe(engine::KeyBuilder& key) const override;
    engine::Value run(const engine::Inputs& in, engine::StageContext& ctx) const override;
    bool upToDate(const std::string& key) const override;

    std::filesystem::path sceneDir() const { return p_.outDir / p_.stem; }

private:
    PublishParams p_;
};

}  // namespace heliograph::publish
