// Back-face cluster culling (backface_clusters.h) against the brute-force per-triangle test:
// a skipped cluster holds only triangles facing away, from eyes all around and close to the mesh.
#include <gtest/gtest.h>

#include <random>

#include "stages/render/backface_clusters.h"

namespace heliograph::render {
namespace {

struct Sphere {
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> indices;
};

// A UV sphere, counter-clockwise seen from outside, triangles ordered ring by ring.
Sphere uvSphere(int segments, int rings) {
    Sphere s;
    for (int r = 0; r <= rings; ++r)
        for (int k = 0; k <= segments; ++k) {
            const double theta = 3.14159265358979 * r / rings, phi = 2 * 3.14159265358979 * k / segments;
            s.positions.push_back(glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi)));
        }
    for (int r = 0; r < rings; ++r)
        for (int k = 0; k < segments; ++k) {
            const std::uint32_t a = r * (segments + 1) + k, b = a + segments + 1;
            s.indices.insert(s.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
        }
    return s;
}

TEST(BackfaceClusters, SkippedClustersHoldOnlyTrianglesFacingAway) {
    const Sphere s = uvSphere(64, 32);
    const auto clusters = buildClusters(s.positions, s.indices);
    ASSERT_EQ(clusters.size(), (s.indices.size() / 3 + kClusterTriangles - 1) / kClusterTriangles);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::size_t skipped = 0, total = 0;
    for (int trial = 0; trial < 200; ++trial) {
        glm::dvec3 dir(u(rng), u(rng), u(rng));
        if (glm::length(dir) < 1e-3) continue;
        const double distance = trial % 2 ? 1.05 + 0.2 * (u(rng) + 1) : 3.0 + 20 * (u(rng) + 1);
        const glm::dvec3 eye = glm::normalize(dir) * distance;
        for (std::size_t c = 0; c < clusters.size(); ++c) {
            ++total;
            if (!facesAway(clusters[c], eye)) continue;
            ++skipped;
            for (std::size_t t = c * kClusterTriangles; t < std::min(s.indices.size() / 3, (c + 1) * kClusterTriangles); ++t) {
                glm::dvec3 p0(s.positions[s.indices[3 * t]]), p1(s.positions[s.indices[3 * t + 1]]),
                    p2(s.positions[s.indices[3 * t + 2]]);
                const glm::dvec3 n = glm::cross(p1 - p0, p2 - p0);
                if (glm::length(n) == 0.0) continue;
                ASSERT_GE(glm::dot(n, p0 - eye), 0.0) << "cluster " << c << " triangle " << t << " faces the eye";
            }
        }
    }
    // Not vacuous: each cluster here is a whole ring of the sphere (a wide cone), and half the
    // eyes are close, yet a fifth of the clusters are skipped (measured 22 %).
    EXPECT_GT(double(skipped) / double(total), 0.15);
}

TEST(BackfaceClusters, RunsCoverEveryKeptClusterOnceAndMergeNeighbours) {
    const Sphere s = uvSphere(64, 32);
    const auto clusters = buildClusters(s.positions, s.indices);
    const std::uint32_t triangles = std::uint32_t(s.indices.size() / 3);
    const glm::dvec3 eye(0.0, 0.0, 4.0);
    const auto runs = visibleRuns(clusters, triangles, eye);
    std::vector<int> covered(triangles, 0);
    for (std::size_t k = 1; k < runs.size(); ++k) EXPECT_GT(runs[k].first, runs[k - 1].first + runs[k - 1].count);
    for (const auto& r : runs)
        for (std::uint32_t t = r.first; t < r.first + r.count; ++t) ++covered[t];
    for (std::uint32_t t = 0; t < triangles; ++t)
        EXPECT_EQ(covered[t], facesAway(clusters[t / kClusterTriangles], eye) ? 0 : 1) << t;
    // The camera inside the bounding sphere of a cluster keeps it.
    EXPECT_FALSE(facesAway(clusters[0], clusters[0].center));
}

TEST(BackfaceClusters, ConesWiderThanAHemisphereAreNeverSkipped) {
    // Two triangles facing opposite ways in one cluster.
    std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    std::vector<std::uint32_t> idx = {0, 1, 2, 0, 2, 1};
    const auto clusters = buildClusters(p, idx);
    ASSERT_EQ(clusters.size(), 1u);
    for (double z : {-5.0, 5.0}) EXPECT_FALSE(facesAway(clusters[0], glm::dvec3(0.2, 0.2, z)));
}

}  // namespace
}  // namespace heliograph::render
