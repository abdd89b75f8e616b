#include "stages/render/draw_list.h"

#include <fmt/format.h>

#include <algorithm>

namespace heliograph::render {

MaterialTable materialTable(const scene::Scene& scene) {
    MaterialTable t{scene.materials};
    t.materials.push_back(scene::Material{});
    return t;
}

int MaterialTable::resolve(int rangeMaterial, int instanceMaterial) const {
    const int m = rangeMaterial >= 0 ? rangeMaterial : instanceMaterial;
    return m >= 0 && m < fallback() ? m : fallback();
}

VertexColors vertexColorsOf(const scene::Material& material, bool fallbackMaterial, bool meshHasColors) {
    if (!meshHasColors) return VertexColors::None;
    if (fallbackMaterial) return VertexColors::Replace;
    return material.vertexColor ? VertexColors::Multiply : VertexColors::None;
}

bool mirrored(const Draw& d) { return glm::determinant(glm::dmat3(d.world)) < 0.0; }

std::vector<Draw> buildDraws(const scene::Scene& scene, const MaterialTable& table,
                             const std::map<int, GpuMesh>& meshes) {
    std::vector<Draw> draws;
    std::uint64_t triangles = 0;
    for (const auto& inst : scene.instances) {
        auto it = meshes.find(inst.mesh);
        if (it == meshes.end()) continue;
        const GpuMesh& gm = it->second;
        for (std::uint32_t r = 0; r < gm.ranges.size(); ++r) {
            if (gm.ranges[r].material == -2 || gm.ranges[r].indexCount == 0) continue;  // holes
            const int material = table.resolve(gm.ranges[r].material, inst.materialOverride);
            const scene::Material& m = table.materials[material];
            draws.push_back(Draw{
                .mesh = inst.mesh,
                .range = r,
                .material = material,
                .world = inst.worldTransform,
                .vertexColors = vertexColorsOf(m, material == table.fallback(), gm.hasColors),
                .doubleSided = gm.doubleSided || m.doubleSided,
                .blended = m.alphaMode == scene::AlphaMode::Blend,
                .masked = m.alphaMode == scene::AlphaMode::Mask,
                .firstTriangle = triangles,
            });
            triangles += gm.ranges[r].indexCount / 3;
        }
    }
    return draws;
}

std::uint64_t triangleCount(const std::vector<Draw>& draws, const std::map<int, GpuMesh>& meshes) {
    std::uint64_t n = 0;
    for (const Draw& d : draws) n += meshes.at(d.mesh).ranges[d.range].indexCount / 3;
    return n;
}

int drawFeatures(VertexColors vertexColors, int present) {
    return (present ? FEATURE_UV : 0) | (present & (1 << TEX_NORMAL) ? FEATURE_TANGENT : 0) |
           (vertexColors != VertexColors::None ? FEATURE_COLOR : 0);
}

std::string forwardReason(const std::vector<Draw>& draws, std::uint64_t triangles, const RenderSettings& settings) {
    if (!settings.visibilityBuffer) return "the visibility buffer is off";
    if (std::any_of(draws.begin(), draws.end(), [](const Draw& d) { return d.blended; }))
        return "the scene has alpha-blended materials";
    if (triangles > VIS_MAX_TRIANGLES)
        return fmt::format("{} triangles exceed the visibility buffer's {}", triangles, VIS_MAX_TRIANGLES);
    return {};
}

std::vector<std::size_t> drawOrder(const std::vector<Draw>& draws, const std::map<int, GpuMesh>& meshes,
                                   const glm::dmat4& objectSpin, const glm::dmat4& view) {
    std::vector<std::size_t> order;
    std::vector<std::pair<double, std::size_t>> blended;  // (distance, draw)
    for (std::size_t i = 0; i < draws.size(); ++i) {
        if (!draws[i].blended) {
            order.push_back(i);
            continue;
        }
        const glm::dvec3 c(objectSpin * draws[i].world * glm::dvec4(meshes.at(draws[i].mesh).center, 1.0));
        blended.push_back({-(view * glm::dvec4(c, 1.0)).z, i});
    }
    std::stable_sort(blended.begin(), blended.end(), [](auto& a, auto& b) { return a.first > b.first; });
    for (auto& b : blended) order.push_back(b.second);
    return order;
}

gpu_layout::DrawUniforms drawUniforms(const Draw& d, const GpuMesh& gm, const glm::dmat4& objectSpin) {
    const glm::dmat4 model = objectSpin * d.world;
    return {
        .model = glm::mat4(model),
        .normalMatrix = glm::mat4(glm::mat3(glm::transpose(glm::inverse(glm::dmat3(model))))),
        .flags = glm::vec4(float(d.vertexColors), d.doubleSided ? 1.0f : 0.0f, mirrored(d) ? 1.0f : 0.0f, 0.0f),
        .ids = glm::ivec4(int(d.firstTriangle), int(gm.indexBase + gm.ranges[d.range].firstIndex), int(gm.vertexBase),
                          d.material),
    };
}

std::vector<TriangleRun> visibleRuns(const Draw& d, const GpuMesh& gm, const ClusterCulling& culling) {
    const std::uint32_t triangles = gm.ranges[d.range].indexCount / 3;
    if (!culling.enabled || d.doubleSided) return {{0, triangles}};
    const glm::dvec3 eye(glm::inverse(culling.objectSpin * d.world) * glm::dvec4(culling.eye, 1.0));
    return visibleRuns(gm.clusters[d.range], triangles, eye);
}

std::vector<MaterialRegion> materialRegions(const std::vector<Draw>& draws, const std::map<int, GpuMesh>& meshes,
                                            const glm::dmat4& viewProj, const glm::dmat4& objectSpin,
                                            std::uint32_t width, std::uint32_t height) {
    std::vector<MaterialRegion> regions;
    for (const Draw& d : draws) {
        const GpuMesh& gm = meshes.at(d.mesh);
        const PixelRect r = projectedRect(viewProj * objectSpin * d.world, gm.lo, gm.hi, width, height);
        auto it = std::find_if(regions.begin(), regions.end(), [&](auto& g) { return g.material == d.material; });
        if (it == regions.end()) {
            regions.push_back({d.material, d.features, r});
        } else {
            it->features |= d.features;
            it->rect = unite(it->rect, r);
        }
    }
    return regions;
}

}  // namespace heliograph::render
