// Tangent frames for normal mapping: per-triangle uv derivatives accumulated per vertex (the
// MikkTSpace idea without its welding rules), then Gram-Schmidt against the vertex normal.
#include "stages/subdivide/refine.h"

#include <cmath>

namespace heliograph::subdivide {

void computeTangents(scene::TriangleMesh& mesh) {
    mesh.tangents.clear();
    const std::size_t n = mesh.positions.size();
    if (mesh.uvs.size() != n || mesh.normals.size() != n) return;
    std::vector<glm::vec3> tan(n, glm::vec3(0.0f)), bit(n, glm::vec3(0.0f));
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
        const glm::vec3 e1 = mesh.positions[i1] - mesh.positions[i0];
        const glm::vec3 e2 = mesh.positions[i2] - mesh.positions[i0];
        const glm::vec2 d1 = mesh.uvs[i1] - mesh.uvs[i0];
        const glm::vec2 d2 = mesh.uvs[i2] - mesh.uvs[i0];
        const float det = d1.x * d2.y - d2.x * d1.y;
        if (!(std::fabs(det) > 1e-20f)) continue;  // no uv area: the triangle says nothing
        // Unnormalised on purpose: larger triangles weigh more, like area-weighted normals.
        const float r = 1.0f / det;
        const glm::vec3 sdir = (e1 * d2.y - e2 * d1.y) * r;
        const glm::vec3 tdir = (e2 * d1.x - e1 * d2.x) * r;
        if (!std::isfinite(sdir.x + sdir.y + sdir.z + tdir.x + tdir.y + tdir.z)) continue;
        for (std::uint32_t i : {i0, i1, i2}) {
            tan[i] += sdir;
            bit[i] += tdir;
        }
    }
    mesh.tangents.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3& nn = mesh.normals[i];
        glm::vec3 t = tan[i] - nn * glm::dot(nn, tan[i]);
        float len = glm::length(t);
        if (!(len > 1e-20f)) {
            // Any vector perpendicular to the normal keeps the frame orthonormal.
            t = std::fabs(nn.x) < 0.9f ? glm::cross(nn, glm::vec3(1, 0, 0)) : glm::cross(nn, glm::vec3(0, 1, 0));
            len = glm::length(t);
            if (!(len > 0.0f)) t = glm::vec3(1, 0, 0), len = 1.0f;
        }
        t /= len;
        const float w = glm::dot(glm::cross(nn, t), bit[i]) < 0.0f ? -1.0f : 1.0f;
        mesh.tangents[i] = glm::vec4(t, w);
    }
}

}  // namespace heliograph::subdivide
