#include "stages/subdivide/subdivide_stage.h"

#include "formats/scene_codec.h"
#include "stages/subdivide/refine.h"

#include <fmt/format.h>

namespace heliograph::subdivide {
using engine::Value;

void SubdivideStage::describe(engine::KeyBuilder& key) const {
    key.add("level", level_).add("tangents", tangents_).add("format", scene::kSceneCodecVersion);
}

scene::Mesh triangleCage(const scene::Mesh& original, const scene::TriangleMesh& t) {
    scene::Mesh m;
    m.name = original.name;
    m.points = t.positions;
    m.faceVertexCounts.assign(t.indices.size() / 3, 3);
    m.faceVertexIndices.assign(t.indices.begin(), t.indices.end());
    m.normals.values = t.normals;
    m.st.values = t.uvs;
    m.tangents.values = t.tangents;
    if (!t.colors.empty()) {
        for (const auto& c : t.colors) {
            m.displayColor.values.emplace_back(c.x, c.y, c.z);
            m.displayOpacity.values.push_back(c.w);
        }
    }
    m.doubleSided = t.doubleSided;
    m.subdivision.scheme = scene::SubdivisionScheme::None;
    m.material = original.material;
    for (const auto& r : t.ranges) {
        scene::GeomSubset g;
        g.name = fmt::format("range{}", m.subsets.size());
        g.material = r.material;
        for (std::uint32_t f = r.firstIndex / 3; f < (r.firstIndex + r.indexCount) / 3; ++f)
            g.faceIndices.push_back(int(f));
        m.subsets.push_back(std::move(g));
    }
    return m;
}

Value SubdivideStage::run(const engine::Inputs& in, engine::StageContext& ctx) const {
    scene::Scene s = *in.get<scene::Scene>(0);
    for (auto& mesh : s.meshes) {
        if (mesh.subdivision.scheme == scene::SubdivisionScheme::None || mesh.faceVertexCounts.empty()) continue;
        std::vector<std::string> warnings;
        RefineOptions o;
        o.wantTangents = tangents_;
        o.source = s.sourcePath;
        o.warnings = &warnings;
        scene::TriangleMesh t = refineMesh(mesh, level_, o);
        for (const auto& w : warnings) ctx.warn(w);
        mesh = triangleCage(mesh, t);
    }
    return Value::make<scene::Scene>(std::move(s));
}

void SubdivideStage::save(const Value& v, engine::ArtifactWriter& out, engine::StageContext&) const {
    out.write("scene.bin", scene::encodeScene(*v.get<scene::Scene>()));
}

Value SubdivideStage::load(const engine::ArtifactReader& in, engine::StageContext&) const {
    return Value::make<scene::Scene>(scene::decodeScene(in.read("scene.bin")));
}

}  // namespace heliograph::subdivide
