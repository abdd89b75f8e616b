#include "stages/render/backface_clusters.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace heliograph::render {

std::vector<TriangleCluster> buildClusters(std::span<const glm::vec3> positions,
                                           std::span<const std::uint32_t> indices) {
    const std::size_t triangles = indices.size() / 3;
    std::vector<TriangleCluster> clusters;
    clusters.reserve((triangles + kClusterTriangles - 1) / kClusterTriangles);
    for (std::size_t first = 0; first < triangles; first += kClusterTriangles) {
        const std::size_t last = std::min(triangles, first + kClusterTriangles);
        glm::dvec3 lo(1e300), hi(-1e300), normalSum(0.0);
        std::vector<glm::dvec3> normals;
        normals.reserve(last - first);
        bool degenerate = false;
        for (std::size_t t = first; t < last; ++t) {
            glm::dvec3 p[3];
            for (int k = 0; k < 3; ++k) {
                p[k] = glm::dvec3(positions[indices[3 * t + k]]);
                lo = glm::min(lo, p[k]), hi = glm::max(hi, p[k]);
            }
            glm::dvec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
            const double len = glm::length(n);
            // A zero-area triangle has no facing of its own: the rasteriser draws nothing of it.
            if (!(len > 0.0)) continue;
            if (!std::isfinite(len)) degenerate = true;
            normals.push_back(n / len);
            normalSum += n / len;
        }
        TriangleCluster c;
        c.center = (lo + hi) * 0.5;
        for (std::size_t t = first; t < last; ++t)
            for (int k = 0; k < 3; ++k)
                c.radius = std::max(c.radius, glm::length(glm::dvec3(positions[indices[3 * t + k]]) - c.center));
        const double sumLength = glm::length(normalSum);
        if (degenerate || normals.empty() || !(sumLength > 1e-12)) {
            c.halfAngle = std::numbers::pi;  // kept always
        } else {
            c.axis = normalSum / sumLength;
            double minCos = 1.0;
            for (const auto& n : normals) minCos = std::min(minCos, glm::dot(n, c.axis));
            c.halfAngle = std::acos(std::clamp(minCos, -1.0, 1.0));
        }
        clusters.push_back(c);
    }
    return clusters;
}

bool facesAway(const TriangleCluster& c, const glm::dvec3& eye) {
    if (c.halfAngle >= 0.5 * std::numbers::pi) return false;
    // A triangle faces away when dot(n, v - eye) > 0. For v within the sphere and n within the
    // cone: dot(n, v - eye) >= dot(n, d) - r with d = centre - eye, and dot(n, d) >=
    // |d| cos(phi + halfAngle), phi the angle between the axis and d. So every triangle faces
    // away when |d| cos(phi + halfAngle) > r.
    const glm::dvec3 d = c.center - eye;
    const double dist = glm::length(d);
    if (!(dist > c.radius)) return false;
    const double phi = std::acos(std::clamp(glm::dot(c.axis, d) / dist, -1.0, 1.0));
    const double angle = phi + c.halfAngle;
    if (angle >= 0.5 * std::numbers::pi) return false;
    // A relative margin for the float positions the rasteriser actually sees.
    return dist * std::cos(angle) > c.radius * (1.0 + 1e-6) + 1e-9 * dist;
}

std::vector<TriangleRun> visibleRuns(const std::vector<TriangleCluster>& clusters, std::uint32_t triangles,
                                     const glm::dvec3& eye) {
    std::vector<TriangleRun> runs;
    for (std::size_t k = 0; k < clusters.size(); ++k) {
        if (facesAway(clusters[k], eye)) continue;
        const std::uint32_t first = std::uint32_t(k) * kClusterTriangles;
        const std::uint32_t count = std::min(triangles - first, kClusterTriangles);
        if (!runs.empty() && runs.back().first + runs.back().count == first) runs.back().count += count;
        else runs.push_back({first, count});
    }
    return runs;
}

}  // namespace heliograph::render
