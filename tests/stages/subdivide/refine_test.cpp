#include "stages/subdivide/refine.h"

#include "pipeline/core/error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>
#include <set>

namespace heliograph::subdivide {
namespace {

using scene::Mesh;
using scene::SubdivisionScheme;
using scene::TriangleMesh;

// A cube of half-size 1 with faces counter-clockwise from outside: -z, +z, -y, +y, -x, +x.
Mesh cube(SubdivisionScheme scheme = SubdivisionScheme::CatmullClark) {
    Mesh m;
    m.name = "/World/Cube";
    m.points = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    m.faceVertexCounts = {4, 4, 4, 4, 4, 4};
    m.faceVertexIndices = {0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4, 3, 7, 6, 2, 0, 4, 7, 3, 1, 2, 6, 5};
    m.subdivision.scheme = scheme;
    return m;
}

Mesh tetrahedron() {
    Mesh m;
    m.name = "/World/Tet";
    m.points = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
    m.faceVertexCounts = {3, 3, 3, 3};
    // Counter-clockwise from outside.
    m.faceVertexIndices = {0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2};
    m.subdivision.scheme = SubdivisionScheme::Loop;
    return m;
}

Mesh octahedron() {
    Mesh m;
    m.name = "/World/Octa";
    m.points = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    m.faceVertexCounts = std::vector<int>(8, 3);
    m.faceVertexIndices = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
    m.subdivision.scheme = SubdivisionScheme::Loop;
    return m;
}

std::size_t triangleCount(const TriangleMesh& t) {
    std::size_t n = 0;
    for (const auto& r : t.ranges) n += r.indexCount / 3;
    EXPECT_EQ(n * 3, t.indices.size());
    return n;
}

glm::vec3 faceNormalOf(const Mesh& m, int f) {
    int start = 0;
    for (int i = 0; i < f; ++i) start += m.faceVertexCounts[i];
    const glm::vec3 a = m.points[m.faceVertexIndices[start]];
    const glm::vec3 b = m.points[m.faceVertexIndices[start + 1]];
    const glm::vec3 c = m.points[m.faceVertexIndices[start + 2]];
    return glm::normalize(glm::cross(b - a, c - a));
}

// Every point on the inner side of every (planar, convex) cage face.
void expectInsideConvexCage(const Mesh& m, const TriangleMesh& t, float eps = 1e-5f) {
    int start = 0;
    for (std::size_t f = 0; f < m.faceVertexCounts.size(); ++f) {
        const glm::vec3 n = faceNormalOf(m, static_cast<int>(f));
        const glm::vec3 o = m.points[m.faceVertexIndices[start]];
        for (const glm::vec3& p : t.positions) ASSERT_LE(glm::dot(p - o, n), eps) << "face " << f;
        start += m.faceVertexCounts[f];
    }
}

TEST(subdivideRefine, CubeHasSixTimesFourToTheLevelQuads) {
    for (int level = 0; level <= 3; ++level) {
        const TriangleMesh t = refineMesh(cube(), level);
        const std::size_t quads = 6u << (2 * level);
        EXPECT_EQ(triangleCount(t), 2 * quads) << "level " << level;
        ASSERT_EQ(t.ranges.size(), 1u);
        EXPECT_EQ(t.ranges[0].material, -1);
        // Closed cube: V - E + F = 2 with E = 2F for quads, so V = F + 2.
        EXPECT_EQ(t.positions.size(), quads + 2) << "level " << level;
        EXPECT_EQ(t.normals.size(), t.positions.size());
    }
}

TEST(subdivideRefine, LimitSurfaceLiesInsideTheCage) {
    const Mesh m = cube();
    const TriangleMesh t = refineMesh(m, 3);
    for (const glm::vec3& p : t.positions) {
        EXPECT_LE(std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)}), 1.0f);
        // Smooth: no point reaches a cage corner or edge.
        EXPECT_LT(std::fabs(p.x) + std::fabs(p.y) + std::fabs(p.z), 3.0f - 0.1f);
    }
    expectInsideConvexCage(m, t);

    // A cage whose hull is not its bounding box: a triangular prism, rotated.
    Mesh prism;
    prism.name = "/World/Prism";
    prism.points = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 3}, {2, 0, 3}, {0, 2, 3}};
    prism.faceVertexCounts = {3, 3, 4, 4, 4};
    prism.faceVertexIndices = {0, 2, 1, 3, 4, 5, 0, 1, 4, 3, 1, 2, 5, 4, 2, 0, 3, 5};
    const TriangleMesh tp = refineMesh(prism, 3);
    expectInsideConvexCage(prism, tp);
}

TEST(subdivideRefine, LimitNormalsPointOutwardAndAreUnit) {
    const TriangleMesh t = refineMesh(cube(), 2);
    for (std::size_t i = 0; i < t.positions.size(); ++i) {
        EXPECT_NEAR(glm::length(t.normals[i]), 1.0f, 1e-4f);
        EXPECT_GT(glm::dot(t.normals[i], glm::normalize(t.positions[i])), 0.5f);
    }
    // Triangle winding agrees with the normals (counter-clockwise from outside).
    for (std::size_t k = 0; k < t.indices.size(); k += 3) {
        const glm::vec3 a = t.positions[t.indices[k]], b = t.positions[t.indices[k + 1]], c = t.positions[t.indices[k + 2]];
        const glm::vec3 n = glm::cross(b - a, c - a);
        EXPECT_GT(glm::dot(n, t.normals[t.indices[k]]), 0.0f);
    }
}

TEST(subdivideRefine, LeftHandedFlipsNormalsAndWinding) {
    Mesh m = cube();
    m.leftHanded = true;
    const TriangleMesh t = refineMesh(m, 2);
    for (std::size_t i = 0; i < t.positions.size(); ++i)
        EXPECT_LT(glm::dot(t.normals[i], glm::normalize(t.positions[i])), -0.5f);
    for (std::size_t k = 0; k < t.indices.size(); k += 3) {
        const glm::vec3 a = t.positions[t.indices[k]], b = t.positions[t.indices[k + 1]], c = t.positions[t.indices[k + 2]];
        EXPECT_LT(glm::dot(glm::cross(b - a, c - a), glm::normalize(a)), 0.0f);
    }
    // Scheme none: the faceted normals flip as well.
    m.subdivision.scheme = SubdivisionScheme::None;
    const TriangleMesh f = refineMesh(m, 0);
    for (std::size_t i = 0; i < f.positions.size(); ++i) EXPECT_LT(glm::dot(f.normals[i], f.positions[i]), 0.0f);
}

TEST(subdivideRefine, InfinitelySharpCreasesKeepCubeEdgesStraight) {
    Mesh m = cube();
    // All 12 edges, one crease each, at USD's SHARPNESS_INFINITE.
    const int edges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    for (const auto& e : edges) {
        m.subdivision.creaseIndices.push_back(e[0]);
        m.subdivision.creaseIndices.push_back(e[1]);
        m.subdivision.creaseLengths.push_back(2);
        m.subdivision.creaseSharpnesses.push_back(10.0f);
    }
    for (int level = 1; level <= 3; ++level) {
        const TriangleMesh t = refineMesh(m, level);
        int onEdges = 0, atCorners = 0;
        for (const glm::vec3& p : t.positions) {
            EXPECT_LE(std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)}), 1.0f + 1e-5f);
            int atFace = 0;
            for (int a = 0; a < 3; ++a) atFace += std::fabs(std::fabs(p[a]) - 1.0f) < 1e-5f;
            onEdges += atFace >= 2;
            atCorners += atFace == 3;
        }
        // Each edge keeps 2^L - 1 interior points on its line, plus the 8 corners.
        EXPECT_EQ(onEdges, 12 * ((1 << level) - 1) + 8) << "level " << level;
        EXPECT_EQ(atCorners, 8);
    }
    // One sharpness per edge (len(sharpnesses) != len(lengths)) reads as the same edges given
    // as separate creases with one sharpness each.
    Mesh chain = cube(), separate = cube();
    chain.subdivision.creaseIndices = {0, 1, 2, 3, 0};
    chain.subdivision.creaseLengths = {5};
    chain.subdivision.creaseSharpnesses = {10, 2, 10, 0.5f};
    separate.subdivision.creaseIndices = {0, 1, 1, 2, 2, 3, 3, 0};
    separate.subdivision.creaseLengths = {2, 2, 2, 2};
    separate.subdivision.creaseSharpnesses = {10, 2, 10, 0.5f};
    std::vector<std::string> warnings;
    RefineOptions o;
    o.warnings = &warnings;
    const TriangleMesh a = refineMesh(chain, 2, o), b = refineMesh(separate, 2, o);
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    ASSERT_EQ(a.positions.size(), b.positions.size());
    for (std::size_t i = 0; i < a.positions.size(); ++i) EXPECT_EQ(a.positions[i], b.positions[i]);
    // Sharpness above 10 is as infinite as 10 (Sdc clamps), and negative is smooth (max(0, s)).
    separate.subdivision.creaseSharpnesses = {25, 2, 10, 0.5f};
    const TriangleMesh c = refineMesh(separate, 2, o);
    for (std::size_t i = 0; i < a.positions.size(); ++i) EXPECT_EQ(a.positions[i], c.positions[i]);
    separate.subdivision.creaseSharpnesses = {-3, -3, -3, -3};
    const TriangleMesh d = refineMesh(separate, 2, o), smooth = refineMesh(cube(), 2);
    for (std::size_t i = 0; i < a.positions.size(); ++i) EXPECT_EQ(d.positions[i], smooth.positions[i]);
}

TEST(subdivideRefine, MismatchedCreaseDataIsIgnoredWithAWarning) {
    Mesh m = cube();
    m.subdivision.creaseIndices = {0, 1, 2};
    m.subdivision.creaseLengths = {3};
    m.subdivision.creaseSharpnesses = {10, 10, 10};  // neither per crease (1) nor per edge (2)
    std::vector<std::string> warnings;
    RefineOptions o;
    o.warnings = &warnings;
    const TriangleMesh creased = refineMesh(m, 1, o);
    const TriangleMesh smooth = refineMesh(cube(), 1);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("/World/Cube"), std::string::npos);
    ASSERT_EQ(creased.positions.size(), smooth.positions.size());
    for (std::size_t i = 0; i < smooth.positions.size(); ++i) EXPECT_EQ(creased.positions[i], smooth.positions[i]);
    // Indices past the points: a warning, not a read out of range.
    m.subdivision.creaseIndices = {0, 100};
    m.subdivision.creaseLengths = {2};
    m.subdivision.creaseSharpnesses = {10};
    warnings.clear();
    refineMesh(m, 1, o);
    EXPECT_EQ(warnings.size(), 1u);
}

TEST(subdivideRefine, HolesRemoveFaces) {
    Mesh m = cube();
    m.subdivision.holeIndices = {0, 3};
    for (int level = 0; level <= 2; ++level) {
        const TriangleMesh t = refineMesh(m, level);
        EXPECT_EQ(triangleCount(t), 2u * (4u << (2 * level))) << "level " << level;
        for (std::uint32_t i : t.indices) ASSERT_LT(i, t.positions.size());
    }
    // A hole index past the faces is a warning.
    std::vector<std::string> warnings;
    RefineOptions o;
    o.warnings = &warnings;
    m.subdivision.holeIndices = {7};
    EXPECT_EQ(triangleCount(refineMesh(m, 1, o)), 48u);
    EXPECT_EQ(warnings.size(), 1u);
}

TEST(subdivideRefine, InfinitelySharpCornerKeepsItsVertex) {
    Mesh m = cube();
    m.subdivision.cornerIndices = {6};
    m.subdivision.cornerSharpnesses = {10.0f};
    const TriangleMesh t = refineMesh(m, 2);
    int fixed = 0;
    for (const glm::vec3& p : t.positions) fixed += glm::length(p - glm::vec3(1, 1, 1)) < 1e-5f;
    EXPECT_EQ(fixed, 1);
    const TriangleMesh s = refineMesh(cube(), 2);
    for (const glm::vec3& p : s.positions) EXPECT_GT(glm::length(p - glm::vec3(1, 1, 1)), 0.1f);
}

TEST(subdivideRefine, BilinearKeepsPointsOnTheCageFaces) {
    const TriangleMesh t = refineMesh(cube(SubdivisionScheme::Bilinear), 2);
    EXPECT_EQ(triangleCount(t), 2u * 96u);
    for (const glm::vec3& p : t.positions)
        EXPECT_NEAR(std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)}), 1.0f, 1e-6f);
    for (std::size_t i = 0; i < t.normals.size(); ++i) EXPECT_GT(glm::dot(t.normals[i], t.positions[i]), 0.0f);
}

TEST(subdivideRefine, LoopOnTetrahedronAndOctahedron) {
    for (const Mesh& m : {tetrahedron(), octahedron()}) {
        for (int level = 0; level <= 3; ++level) {
            const TriangleMesh t = refineMesh(m, level);
            EXPECT_EQ(triangleCount(t), m.faceVertexCounts.size() << (2 * level)) << m.name;
            expectInsideConvexCage(m, t);
            for (std::size_t i = 0; i < t.positions.size(); ++i) {
                EXPECT_NEAR(glm::length(t.normals[i]), 1.0f, 1e-4f);
                EXPECT_GT(glm::dot(t.normals[i], t.positions[i]), 0.0f) << m.name;
            }
        }
    }
}

TEST(subdivideRefine, LoopNeedsTriangles) {
    Mesh m = cube(SubdivisionScheme::Loop);
    try {
        refineMesh(m, 1);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/World/Cube"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("loop"), std::string::npos) << e.what();
    }
}

TEST(subdivideRefine, SchemeNoneIsFacetedWithoutNormals) {
    const TriangleMesh t = refineMesh(cube(SubdivisionScheme::None), 3);  // level is ignored
    EXPECT_EQ(triangleCount(t), 12u);
    EXPECT_EQ(t.positions.size(), 24u);  // each corner split per face
    for (std::size_t k = 0; k < t.indices.size(); k += 3) {
        const glm::vec3 a = t.positions[t.indices[k]], b = t.positions[t.indices[k + 1]], c = t.positions[t.indices[k + 2]];
        const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(glm::dot(t.normals[t.indices[k + j]], n), 1.0f, 1e-6f);
        EXPECT_GT(glm::dot(n, a), 0.0f);
    }
}

TEST(subdivideRefine, SchemeNoneUsesAuthoredNormals) {
    Mesh m = cube(SubdivisionScheme::None);
    for (const glm::vec3& p : m.points) m.normals.values.push_back(glm::normalize(p));
    TriangleMesh t = refineMesh(m, 0);
    EXPECT_EQ(t.positions.size(), 8u);
    for (std::size_t i = 0; i < t.positions.size(); ++i) EXPECT_NEAR(glm::dot(t.normals[i], glm::normalize(t.positions[i])), 1.0f, 1e-6f);

    // Uniform normals: one per face, vertices split per face.
    m.normals.values.clear();
    for (int f = 0; f < 6; ++f) m.normals.values.push_back(faceNormalOf(m, f));
    m.normals.interpolation = scene::Interpolation::Uniform;
    t = refineMesh(m, 0);
    EXPECT_EQ(t.positions.size(), 24u);

    // Indexed faceVarying normals sharing one value per face.
    m.normals.interpolation = scene::Interpolation::FaceVarying;
    m.normals.indices.clear();
    for (int f = 0; f < 6; ++f)
        for (int k = 0; k < 4; ++k) m.normals.indices.push_back(f);
    t = refineMesh(m, 0);
    EXPECT_EQ(t.positions.size(), 24u);
    for (std::size_t i = 0; i < t.positions.size(); ++i) EXPECT_GT(glm::dot(t.normals[i], t.positions[i]), 0.0f);

    // A pentagon fans into three triangles.
    Mesh pent;
    pent.name = "pent";
    pent.subdivision.scheme = SubdivisionScheme::None;
    for (int i = 0; i < 5; ++i) pent.points.push_back({std::cos(i * 1.2566f), std::sin(i * 1.2566f), 0});
    pent.faceVertexCounts = {5};
    pent.faceVertexIndices = {0, 1, 2, 3, 4};
    t = refineMesh(pent, 0);
    EXPECT_EQ(triangleCount(t), 3u);
    EXPECT_EQ(t.positions.size(), 5u);
    EXPECT_NEAR(t.normals[0].z, 1.0f, 1e-6f);
}

TEST(subdivideRefine, InvalidTopologyIsAnInputErrorNamingTheMesh) {
    auto expectError = [](Mesh m, const char* what) {
        m.name = "/World/Bad";
        for (int level : {0, 2}) {
            for (auto scheme : {SubdivisionScheme::CatmullClark, SubdivisionScheme::None}) {
                m.subdivision.scheme = scheme;
                try {
                    refineMesh(m, level);
                    ADD_FAILURE() << what << ": no error";
                } catch (const InputError& e) {
                    EXPECT_NE(std::string(e.what()).find("/World/Bad"), std::string::npos) << e.what();
                }
            }
        }
    };
    Mesh m = cube();
    m.faceVertexCounts[2] = 2;
    m.faceVertexCounts[3] = 6;
    expectError(m, "face of two");
    m = cube();
    m.faceVertexIndices[5] = 8;
    expectError(m, "index out of range");
    m = cube();
    m.faceVertexIndices[5] = -1;
    expectError(m, "negative index");
    m = cube();
    m.faceVertexCounts.push_back(3);
    expectError(m, "counts past indices");
    m = cube();
    m.faceVertexIndices.push_back(0);
    expectError(m, "indices left over");
    m = cube();
    m.points[3].y = std::numeric_limits<float>::quiet_NaN();
    expectError(m, "NaN point");
    m = cube();
    m.faceVertexCounts[0] = std::numeric_limits<int>::max();
    expectError(m, "huge count");
}

TEST(subdivideRefine, DegenerateAndNonManifoldCagesNeverCrash) {
    // Whatever OpenSubdiv makes of these, the answer is a mesh or an InputError.
    std::vector<Mesh> cages;
    Mesh m = cube();
    m.faceVertexIndices[1] = m.faceVertexIndices[0];  // repeated vertex in a face
    cages.push_back(m);
    m = cube();
    for (int k = 0; k < 4; ++k) m.faceVertexIndices[4 + k] = m.faceVertexIndices[k];  // duplicate face
    cages.push_back(m);
    m = cube();
    m.faceVertexCounts.push_back(3);  // a fin on edge 0-1: three faces share it
    m.points.push_back({0, -2, -2});
    m.faceVertexIndices.insert(m.faceVertexIndices.end(), {0, 1, 8});
    cages.push_back(m);
    m = cube();
    m.faceVertexCounts = {3};
    m.faceVertexIndices = {2, 2, 2};
    cages.push_back(m);
    m = cube();  // flipped face: inconsistent orientation
    std::swap(m.faceVertexIndices[1], m.faceVertexIndices[3]);
    cages.push_back(m);
    m = cube();  // unused points
    m.points.push_back({5, 5, 5});
    cages.push_back(m);
    for (std::size_t i = 0; i < cages.size(); ++i) {
        for (int level = 0; level <= 2; ++level) {
            try {
                const TriangleMesh t = refineMesh(cages[i], level);
                for (std::uint32_t idx : t.indices) ASSERT_LT(idx, t.positions.size());
                for (const glm::vec3& p : t.positions) ASSERT_TRUE(std::isfinite(p.x + p.y + p.z)) << "cage " << i;
            } catch (const InputError&) {
            }
        }
    }
}

// A cube whose six faces are separate uv islands in a 3 x 2 atlas; each face has its own
// material so its triangles can be found in the output ranges.
Mesh atlasCube() {
    Mesh m = cube();
    m.st.interpolation = scene::Interpolation::FaceVarying;
    const glm::vec2 corner[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int f = 0; f < 6; ++f) {
        const glm::vec2 o(float(f % 3) / 3.0f, float(f / 3) / 2.0f);
        for (int k = 0; k < 4; ++k) {
            m.st.values.push_back(o + corner[k] * glm::vec2(1.0f / 3.0f, 0.5f));
            m.st.indices.push_back(f * 4 + k);
        }
        scene::GeomSubset s;
        s.name = "face" + std::to_string(f);
        s.faceIndices = {f};
        s.material = 10 + f;
        m.subsets.push_back(s);
    }
    return m;
}

TEST(subdivideRefine, FaceVaryingSeamsAreNotSmeared) {
    const Mesh m = atlasCube();
    for (int level = 1; level <= 3; ++level) {
        const TriangleMesh t = refineMesh(m, level);
        ASSERT_EQ(t.uvs.size(), t.positions.size());
        ASSERT_EQ(t.ranges.size(), 6u);
        // Each island is a (2^L + 1)^2 grid of its own vertices.
        const std::size_t side = (1u << level) + 1;
        EXPECT_EQ(t.positions.size(), 6 * side * side);
        for (const auto& r : t.ranges) {
            const int f = r.material - 10;
            ASSERT_GE(f, 0);
            ASSERT_LT(f, 6);
            EXPECT_EQ(r.indexCount, 6u << (2 * level));
            const glm::vec2 lo(float(f % 3) / 3.0f, float(f / 3) / 2.0f), hi = lo + glm::vec2(1.0f / 3.0f, 0.5f);
            for (std::uint32_t k = r.firstIndex; k < r.firstIndex + r.indexCount; ++k) {
                const glm::vec2 uv = t.uvs[t.indices[k]];
                EXPECT_GE(uv.x, lo.x - 1e-5f);
                EXPECT_LE(uv.x, hi.x + 1e-5f);
                EXPECT_GE(uv.y, lo.y - 1e-5f);
                EXPECT_LE(uv.y, hi.y + 1e-5f);
            }
        }
        for (const glm::vec2& uv : t.uvs) {
            EXPECT_GE(uv.x, -1e-5f);
            EXPECT_LE(uv.x, 1.0f + 1e-5f);
            EXPECT_GE(uv.y, -1e-5f);
            EXPECT_LE(uv.y, 1.0f + 1e-5f);
        }
        // A seam splits vertices but not positions: split copies sit at the same place.
        std::set<std::tuple<float, float, float>> distinct;
        for (const glm::vec3& p : t.positions) distinct.insert({p.x, p.y, p.z});
        EXPECT_EQ(distinct.size(), (6u << (2 * level)) + 2);
    }
}

TEST(subdivideRefine, SharedUvsStaySmoothAcrossFaces) {
    // Vertex-interpolated uv: no seams, so no split vertices.
    Mesh m = cube();
    for (const glm::vec3& p : m.points) m.st.values.push_back(glm::vec2(p.x, p.y) * 0.5f + 0.5f);
    const TriangleMesh t = refineMesh(m, 2);
    EXPECT_EQ(t.uvs.size(), t.positions.size());
    EXPECT_EQ(t.positions.size(), 96u + 2u);
    for (const glm::vec2& uv : t.uvs) {
        EXPECT_GE(uv.x, 0.0f);
        EXPECT_LE(uv.x, 1.0f);
    }
}

TEST(subdivideRefine, ColoursRefineAsPrimvars) {
    Mesh m = cube();
    m.displayColor.values = {{0.25f, 0.5f, 0.75f}};
    m.displayColor.interpolation = scene::Interpolation::Constant;
    TriangleMesh t = refineMesh(m, 1);
    ASSERT_EQ(t.colors.size(), t.positions.size());
    for (const glm::vec4& c : t.colors) EXPECT_EQ(c, glm::vec4(0.25f, 0.5f, 0.75f, 1.0f));

    m.displayColor.values.assign(8, glm::vec3(1, 0, 0));
    m.displayColor.interpolation = scene::Interpolation::Vertex;
    m.displayOpacity.values = {0, 1, 0, 1, 0, 1, 0, 1};
    m.displayOpacity.interpolation = scene::Interpolation::Vertex;
    t = refineMesh(m, 2);
    for (const glm::vec4& c : t.colors) {
        EXPECT_NEAR(c.r, 1.0f, 1e-5f);
        EXPECT_NEAR(c.g, 0.0f, 1e-5f);
        EXPECT_GE(c.a, 0.0f);
        EXPECT_LE(c.a, 1.0f);
    }

    // Uniform colour: each face keeps its own, vertices split along face borders.
    m.displayOpacity = {};
    m.displayColor.values.clear();
    for (int f = 0; f < 6; ++f) m.displayColor.values.push_back(glm::vec3(float(f) / 5.0f));
    m.displayColor.interpolation = scene::Interpolation::Uniform;
    t = refineMesh(m, 2);
    EXPECT_EQ(t.positions.size(), 6u * 25u);
    std::set<int> values;  // to 1e-4: refinement sums weights of equal values, not exactly 1
    for (const glm::vec4& c : t.colors) values.insert(static_cast<int>(std::lround(c.r * 1e4f)));
    EXPECT_EQ(values.size(), 6u);
}

TEST(subdivideRefine, MismatchedPrimvarIsDroppedWithAWarning) {
    Mesh m = cube();
    m.st.values = {{0, 0}, {1, 1}};  // vertex interpolation needs 8
    std::vector<std::string> warnings;
    RefineOptions o;
    o.warnings = &warnings;
    const TriangleMesh t = refineMesh(m, 1, o);
    EXPECT_TRUE(t.uvs.empty());
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("st"), std::string::npos);
    m.st.interpolation = scene::Interpolation::FaceVarying;
    m.st.indices.assign(24, 0);
    m.st.indices[7] = 5;  // past the two values
    warnings.clear();
    EXPECT_TRUE(refineMesh(m, 1, o).uvs.empty());
    EXPECT_EQ(warnings.size(), 1u);
}

TEST(subdivideRefine, SubsetsBecomeMaterialRanges) {
    Mesh m = cube();
    m.material = 3;
    scene::GeomSubset top;
    top.name = "top";
    top.faceIndices = {1, 3};
    top.material = 7;
    m.subsets.push_back(top);
    for (int level : {0, 2}) {
        const TriangleMesh t = refineMesh(m, level);
        ASSERT_EQ(t.ranges.size(), 2u);
        EXPECT_EQ(t.ranges[0].material, 3);
        EXPECT_EQ(t.ranges[0].indexCount, 3u * 2u * (4u << (2 * level)));
        EXPECT_EQ(t.ranges[1].material, 7);
        EXPECT_EQ(t.ranges[1].indexCount, 3u * 2u * (2u << (2 * level)));
        EXPECT_EQ(t.ranges[1].firstIndex, t.ranges[0].indexCount);
        // The subset's triangles are the +z and +y faces.
        for (std::uint32_t k = t.ranges[1].firstIndex; k < t.ranges[1].firstIndex + t.ranges[1].indexCount; ++k) {
            const glm::vec3& p = t.positions[t.indices[k]];
            EXPECT_TRUE(p.z > 0.0f || p.y > 0.0f);
        }
    }
}

TEST(subdivideRefine, TangentsFollowTheUDirection) {
    Mesh quad;
    quad.name = "quad";
    quad.subdivision.scheme = SubdivisionScheme::None;
    quad.points = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
    quad.faceVertexCounts = {4};
    quad.faceVertexIndices = {0, 1, 2, 3};
    quad.st.values = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    RefineOptions o;
    o.wantTangents = true;
    TriangleMesh t = refineMesh(quad, 0, o);
    ASSERT_EQ(t.tangents.size(), t.positions.size());
    for (const glm::vec4& tg : t.tangents) {
        EXPECT_NEAR(tg.x, 1.0f, 1e-6f);
        EXPECT_NEAR(tg.w, 1.0f, 0.0f);
    }
    // Mirrored v: the bitangent sign flips.
    for (glm::vec2& uv : quad.st.values) uv.y = 1.0f - uv.y;
    t = refineMesh(quad, 0, o);
    for (const glm::vec4& tg : t.tangents) EXPECT_EQ(tg.w, -1.0f);
    // Not asked: none.
    EXPECT_TRUE(refineMesh(quad, 0).tangents.empty());
    // Authored tangents pass through for scheme none.
    quad.tangents.values.assign(4, glm::vec4(0, 1, 0, -1));
    t = refineMesh(quad, 0, o);
    for (const glm::vec4& tg : t.tangents) EXPECT_EQ(tg, glm::vec4(0, 1, 0, -1));
    // Subdivided meshes compute theirs.
    Mesh c = atlasCube();
    t = refineMesh(c, 1, o);
    ASSERT_EQ(t.tangents.size(), t.positions.size());
    for (std::size_t i = 0; i < t.tangents.size(); ++i)
        EXPECT_NEAR(glm::dot(glm::vec3(t.tangents[i]), t.normals[i]), 0.0f, 1e-4f);
}

TEST(subdivideRefine, ComplexityNamesMapToLevels) {
    EXPECT_EQ(complexityLevel("low"), 0);
    EXPECT_EQ(complexityLevel("medium"), 1);
    EXPECT_EQ(complexityLevel("high"), 2);
    EXPECT_EQ(complexityLevel("veryhigh"), 3);
    EXPECT_THROW(complexityLevel("ultra"), InputError);
    EXPECT_THROW(complexityLevel("High"), InputError);
    EXPECT_THROW(refineMesh(cube(), -1), InputError);
    EXPECT_THROW(refineMesh(cube(), 9), InputError);
}

TEST(subdivideRefine, ErrorsNameTheSourceFileWhenGiven) {
    Mesh m = cube();
    m.faceVertexIndices[0] = 99;
    RefineOptions o;
    o.source = "assets/robot.usda";
    try {
        refineMesh(m, 1, o);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().file, "assets/robot.usda");
        EXPECT_NE(e.message().find("/World/Cube"), std::string::npos);
    }
}

TEST(subdivideRefine, EmptyMeshGivesEmptyTriangles) {
    Mesh m;
    m.name = "empty";
    const TriangleMesh t = refineMesh(m, 2);
    EXPECT_TRUE(t.indices.empty());
    EXPECT_TRUE(t.ranges.empty());
}

}  // namespace
}  // namespace heliograph::subdivide
