// Generated tangents against the ones Blender's MikkTSpace wrote into the shared glTF models
// (an independent implementation): with TANGENT removed, computeTangents must give back the
// authored frames (direction within a few degrees, the same bitangent sign) at nearly every
// vertex, so a model renders the same with or without its TANGENT attribute (glTF asks for
// MikkTSpace when it is absent). Skipped when ../shared/assets is absent.
#include "formats/gltf/gltf_import.h"
#include "stages/subdivide/refine.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace heliograph::test {
namespace {

struct Agreement {
    std::size_t vertices = 0, signMatches = 0, within5Degrees = 0;
    double worstDegrees = 0;
};

Agreement compareWithAuthored(const std::filesystem::path& file) {
    scene::Scene s = gltf::importGltf(file);
    Agreement a;
    for (const scene::Mesh& m : s.meshes) {
        if (m.tangents.values.empty()) continue;
        subdivide::RefineOptions o;
        o.wantTangents = true;
        scene::TriangleMesh authored = subdivide::refineMesh(m, 0, o);
        scene::Mesh bare = m;
        bare.tangents.values.clear();
        scene::TriangleMesh generated = subdivide::refineMesh(bare, 0, o);
        EXPECT_EQ(generated.positions.size(), authored.positions.size()) << "no mirrored seams through shared vertices";
        for (std::size_t i = 0; i < std::min(authored.tangents.size(), generated.tangents.size()); ++i) {
            const glm::vec4 &ta = authored.tangents[i], &tg = generated.tangents[i];
            ++a.vertices;
            a.signMatches += (ta.w < 0) == (tg.w < 0);
            double c = glm::dot(glm::normalize(glm::vec3(ta)), glm::vec3(tg));
            double deg = std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI;
            a.within5Degrees += deg < 5.0;
            a.worstDegrees = std::max(a.worstDegrees, deg);
        }
    }
    return a;
}

class AuthoredTangents : public ::testing::TestWithParam<const char*> {};

TEST_P(AuthoredTangents, GeneratedTangentsMatchBlendersMikkTSpace) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    auto file = assets / "gltf" / GetParam();
    if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is absent";
    Agreement a = compareWithAuthored(file);
    std::printf("%s: %zu vertices, sign agrees at %zu, within 5 degrees at %zu, worst %.1f degrees\n", GetParam(),
                a.vertices, a.signMatches, a.within5Degrees, a.worstDegrees);
    // Measured: 2508 of 2549 WaterBottle vertices within 5 degrees and of the same sign (98.4 %);
    // the rest sit where MikkTSpace splits a vertex's fans that share no edge (not reproduced).
    ASSERT_GT(a.vertices, 100u);
    EXPECT_GE(a.signMatches, a.vertices * 98 / 100);
    EXPECT_GE(a.within5Degrees, a.vertices * 98 / 100);
}

INSTANTIATE_TEST_SUITE_P(SharedModels, AuthoredTangents,
                         // The shared models whose TANGENT goes with a normal map (Suzanne's and
                         // VertexColorTest's serve no normal map and follow another convention).
                         ::testing::Values("WaterBottle/glTF/WaterBottle.gltf"),
                         [](const auto& info) {
                             std::string n = info.param;
                             return n.substr(0, n.find('/'));
                         });

// A mirrored uv seam through shared vertices: each side keeps its own frame (w = +1 and -1).
TEST(Tangents, MirroredUvSeamThroughSharedVerticesSplitsTheVertices) {
    scene::TriangleMesh m;
    // Two triangles sharing the edge (1, 2); the right one's uvs mirror the left one's.
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {2, 0, 0}};
    m.normals.assign(4, glm::vec3(0, 0, 1));
    m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 0}};
    m.indices = {0, 1, 2, 1, 3, 2};
    subdivide::computeTangents(m);
    ASSERT_EQ(m.positions.size(), 6u);  // vertices 1 and 2 copied for the mirrored side
    ASSERT_EQ(m.tangents.size(), 6u);
    for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(m.tangents[m.indices[c]], glm::vec4(1, 0, 0, 1));
        EXPECT_EQ(m.tangents[m.indices[3 + c]], glm::vec4(-1, 0, 0, -1));
    }
}

}  // namespace
}  // namespace heliograph::test
