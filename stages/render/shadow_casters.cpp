#include "stages/render/shadow_casters.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace heliograph::render {

double maxFacetSag(const scene::TriangleMesh& mesh) {
    if (mesh.normals.size() != mesh.positions.size()) return HUGE_VAL;
    double worst = 0.0;
    auto edge = [&](std::uint32_t a, std::uint32_t b) {
        const glm::dvec3 pa(mesh.positions[a]), pb(mesh.positions[b]);
        const glm::dvec3 na(mesh.normals[a]), nb(mesh.normals[b]);
        const double la = glm::length(na), lb = glm::length(nb);
        const double c = la > 0.0 && lb > 0.0 ? std::clamp(glm::dot(na, nb) / (la * lb), -1.0, 1.0) : -1.0;
        worst = std::max(worst, glm::length(pa - pb) * std::acos(c) / 8.0);
    };
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t i = mesh.indices[t], j = mesh.indices[t + 1], k = mesh.indices[t + 2];
        edge(i, j);
        edge(j, k);
        edge(k, i);
    }
    return worst;
}

std::optional<scene::TriangleMesh> coarserShadowCaster(const scene::Mesh& cage, int level, double tolerance,
                                                       const subdivide::RefineOptions& options) {
    if (cage.subdivision.scheme == scene::SubdivisionScheme::None || level < 2 || !(tolerance > 0.0)) return std::nullopt;
    subdivide::RefineOptions quiet = options;
    quiet.warnings = nullptr;  // the rendered level already reported whatever the cage has
    quiet.wantTangents = false;
    std::size_t ranges = 0;
    for (int l = 1; l < level; ++l) {
        scene::TriangleMesh tri = subdivide::refineMesh(cage, l, quiet);
        if (l == 1) ranges = tri.ranges.size();
        if (tri.indices.empty() || tri.ranges.size() != ranges) return std::nullopt;
        if (maxFacetSag(tri) <= tolerance) return tri;
    }
    return std::nullopt;
}

double shadowTexelWorld(double sphereRadius, std::uint32_t mapSize) {
    return 2.0 * sphereRadius * 1.02 / std::max(1u, mapSize);
}

std::map<int, double> casterTolerances(const scene::Scene& scene, double sphereRadius, std::uint32_t mapSize) {
    std::map<int, double> tolerance;
    for (const auto& inst : scene.instances) {
        const glm::dmat3 m(inst.worldTransform);
        const double scale = std::max({glm::length(m[0]), glm::length(m[1]), glm::length(m[2]), 1e-300});
        const double t = kShadowCasterTexels * shadowTexelWorld(sphereRadius, mapSize) / scale;
        auto [it, fresh] = tolerance.emplace(inst.mesh, t);
        if (!fresh) it->second = std::min(it->second, t);
    }
    return tolerance;
}

}  // namespace heliograph::render
