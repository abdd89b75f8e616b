// Tangent frames for normal mapping, MikkTSpace-compatible (Mikkelsen 2008, the algorithm glTF
// names for meshes without TANGENT): per triangle the uv gradient dp/du, normalised; per corner
// that direction projected into the vertex normal's plane and normalised, weighted by the
// corner's angle (the edges projected into the same plane); summed over the corners of one
// vertex (vertices with the same position, normal and uv are one, as MikkTSpace welds them) and
// one orientation (the sign of the triangle's uv area), normalised. w = +1 where the uv
// orientation is preserved, -1 where mirrored, so the bitangent is w cross(n, t) (glTF's rule).
// A vertex whose triangles disagree in orientation (a mirrored uv seam through shared vertices)
// is split so each side gets its own frame, as MikkTSpace's per-corner output does. MikkTSpace's
// angular threshold (180 degrees: every corner of a group merges) is the default here too; its
// split of one vertex's fans that share no edge is not reproduced (they average together).
#include "stages/subdivide/refine.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

namespace heliograph::subdivide {

namespace {

glm::vec3 projectNormalized(const glm::vec3& v, const glm::vec3& n) {
    glm::vec3 p = v - n * glm::dot(n, v);
    float len = glm::length(p);
    return len > 0.0f && std::isfinite(len) ? p / len : glm::vec3(0.0f);
}

// Vertices with bitwise identical position, normal and uv share a MikkTSpace vertex.
std::vector<std::uint32_t> weldedIds(const scene::TriangleMesh& mesh) {
    struct Key {
        float v[8];
        bool operator==(const Key& o) const { return std::memcmp(v, o.v, sizeof v) == 0; }
    };
    struct Hash {
        std::size_t operator()(const Key& k) const {
            std::size_t h = 1469598103934665603ull;
            const auto* b = reinterpret_cast<const unsigned char*>(k.v);
            for (std::size_t i = 0; i < sizeof k.v; ++i) h = (h ^ b[i]) * 1099511628211ull;
            return h;
        }
    };
    std::unordered_map<Key, std::uint32_t, Hash> ids;
    std::vector<std::uint32_t> out(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::vec3 &p = mesh.positions[i], &n = mesh.normals[i];
        const glm::vec2& uv = mesh.uvs[i];
        Key k{{p.x, p.y, p.z, n.x, n.y, n.z, uv.x, uv.y}};
        out[i] = ids.emplace(k, std::uint32_t(ids.size())).first->second;
    }
    return out;
}

}  // namespace

void computeTangents(scene::TriangleMesh& mesh) {
    mesh.tangents.clear();
    if (mesh.uvs.size() != mesh.positions.size() || mesh.normals.size() != mesh.positions.size()) return;
    const std::size_t triangles = mesh.indices.size() / 3;
    // Per triangle: normalised dp/du and the orientation of its uv mapping.
    std::vector<glm::vec3> dpdu(triangles, glm::vec3(0.0f));
    std::vector<bool> preserving(triangles, true);
    for (std::size_t t = 0; t < triangles; ++t) {
        const std::uint32_t i0 = mesh.indices[3 * t], i1 = mesh.indices[3 * t + 1], i2 = mesh.indices[3 * t + 2];
        const glm::vec3 d1 = mesh.positions[i1] - mesh.positions[i0], d2 = mesh.positions[i2] - mesh.positions[i0];
        const glm::vec2 t21 = mesh.uvs[i1] - mesh.uvs[i0], t31 = mesh.uvs[i2] - mesh.uvs[i0];
        const float area = t21.x * t31.y - t21.y * t31.x;
        preserving[t] = area > 0.0f;
        const glm::vec3 os = d1 * t31.y - d2 * t21.y;  // dp/du times the signed area
        const float len = glm::length(os);
        if (std::fabs(area) > 1e-30f && len > 0.0f && std::isfinite(len)) dpdu[t] = os * ((area > 0 ? 1.0f : -1.0f) / len);
    }
    // A vertex used by triangles of both orientations is split: the mirrored side gets a copy.
    std::vector<int> orientationOf(mesh.positions.size(), 0);  // 0 unused, 1 preserving, -1 mirrored, 2 both
    for (std::size_t c = 0; c < 3 * triangles; ++c) {
        int o = preserving[c / 3] ? 1 : -1, &seen = orientationOf[mesh.indices[c]];
        seen = seen == 0 ? o : seen == o ? o : 2;
    }
    const std::size_t originalCount = mesh.positions.size();
    std::vector<std::uint32_t> mirrorCopy(originalCount, UINT32_MAX);
    for (std::size_t c = 0; c < 3 * triangles; ++c) {
        const std::uint32_t v = mesh.indices[c];
        if (orientationOf[v] != 2 || preserving[c / 3]) continue;
        if (mirrorCopy[v] == UINT32_MAX) {
            mirrorCopy[v] = std::uint32_t(mesh.positions.size());
            mesh.positions.push_back(mesh.positions[v]);
            mesh.normals.push_back(mesh.normals[v]);
            mesh.uvs.push_back(mesh.uvs[v]);
            if (!mesh.colors.empty()) mesh.colors.push_back(mesh.colors[v]);
        }
        mesh.indices[c] = mirrorCopy[v];
    }
    // Angle-weighted sums per welded vertex and orientation.
    const std::vector<std::uint32_t> weld = weldedIds(mesh);
    std::vector<glm::vec3> sum(2 * mesh.positions.size(), glm::vec3(0.0f));
    for (std::size_t t = 0; t < triangles; ++t)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = mesh.indices[3 * t + k];
            const std::uint32_t prev = mesh.indices[3 * t + (k + 2) % 3], next = mesh.indices[3 * t + (k + 1) % 3];
            const glm::vec3& n = mesh.normals[v];
            const glm::vec3 e1 = projectNormalized(mesh.positions[prev] - mesh.positions[v], n);
            const glm::vec3 e2 = projectNormalized(mesh.positions[next] - mesh.positions[v], n);
            const float angle = std::acos(std::clamp(glm::dot(e1, e2), -1.0f, 1.0f));
            sum[2 * weld[v] + (preserving[t] ? 0 : 1)] += angle * projectNormalized(dpdu[t], n);
        }
    mesh.tangents.resize(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        // Copies are the mirrored side of a split vertex; the original keeps the preserving side.
        const bool mirrored = i >= originalCount || orientationOf[i] == -1;
        const glm::vec3& nn = mesh.normals[i];
        glm::vec3 t = sum[2 * weld[i] + (mirrored ? 1 : 0)];
        float len = glm::length(t);
        if (!(len > 1e-20f) || !std::isfinite(len)) {
            // No uv gradient here: any vector perpendicular to the normal keeps the frame orthonormal.
            t = std::fabs(nn.x) < 0.9f ? glm::cross(nn, glm::vec3(1, 0, 0)) : glm::cross(nn, glm::vec3(0, 1, 0));
            len = glm::length(t);
            if (!(len > 0.0f)) t = glm::vec3(1, 0, 0), len = 1.0f;
        }
        mesh.tangents[i] = glm::vec4(t / len, mirrored ? -1.0f : 1.0f);
    }
}

}  // namespace heliograph::subdivide
