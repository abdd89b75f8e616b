// Subdivide as an engine stage: (Scene, level, tangents?) -> the same Scene whose smooth meshes
// are refined triangle cages (scheme none), so the renderer only triangulates them. Kept in the
// cache as a binary scene (formats/scene_codec.h).
#pragma once

#include "formats/scene.h"
#include "pipeline/engine/stage.h"

namespace heliograph::subdivide {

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

}  // namespace heliograph::subdivide
