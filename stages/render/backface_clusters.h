// Back-face culling of whole triangle clusters on the host, before the vertex stage. lavapipe
// runs the vertex stage and primitive assembly on one thread (the other core waits), and a
// closed mesh shows about half its triangles: skipping the clusters that face entirely away
// halves that work. The test is conservative: a cluster is skipped only when every one of its
// triangles faces away from the eye (the rasteriser would cull each of them).
//
// Each cluster is a run of consecutive triangles (refined meshes come out patch by patch, so
// runs are compact) bounded by a sphere, with a cone holding every face normal (the normal
// cones of Shirman & Abi-Ezzi 1993; meshoptimizer's meshlet cones are the same idea).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace heliograph::render {

// Triangles per cluster: one level-3 Catmull-Clark patch of a quad (2 x 8 x 8).
inline constexpr std::uint32_t kClusterTriangles = 128;

struct TriangleCluster {
    glm::dvec3 center{0.0};
    double radius = 0.0;
    glm::dvec3 axis{0.0, 0.0, 1.0};  // unit
    double halfAngle = 0.0;          // radians; >= pi/2: never faces away as a whole
};

// Clusters of kClusterTriangles consecutive triangles of `indices` (a triangle list over
// `positions`), counter-clockwise front faces, all in object space.
std::vector<TriangleCluster> buildClusters(std::span<const glm::vec3> positions,
                                           std::span<const std::uint32_t> indices);

// True when every triangle of the cluster faces away from an eye at `eye` (object space).
bool facesAway(const TriangleCluster& cluster, const glm::dvec3& eye);

// The runs [first, first + count) of triangles of the clusters that do not face away.
struct TriangleRun {
    std::uint32_t first = 0, count = 0;
};
std::vector<TriangleRun> visibleRuns(const std::vector<TriangleCluster>& clusters, std::uint32_t triangles,
                                     const glm::dvec3& eye);

}  // namespace heliograph::render
