// Scheme None: the cage is drawn as authored. Each polygon is fanned from its first (oriented)
// corner; a vertex is split wherever a corner's attributes differ from its neighbours'
// (faceVarying or uniform primvars, faceted normals).
#include "stages/subdivide/cage.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace heliograph::subdivide::detail {

namespace {

using Key = std::array<int, 7>;  // point, face (faceted) or -1, then one value index per attribute

struct KeyHash {
    std::size_t operator()(const Key& k) const {
        std::uint64_t h = 1469598103934665603ull;
        for (int v : k) h = (h ^ static_cast<std::uint32_t>(v)) * 1099511628211ull;
        return static_cast<std::size_t>(h ^ (h >> 29));
    }
};

// Newell's normal: robust for non-planar and concave polygons, zero only when degenerate.
glm::vec3 faceNormal(const Cage& cage, int f) {
    const scene::Mesh& m = *cage.mesh;
    const int n = cage.faceSize(f);
    glm::vec3 sum(0.0f);
    for (int k = 0; k < n; ++k) {
        const glm::vec3& a = m.points[m.faceVertexIndices[cage.authoredCorner(f, k)]];
        const glm::vec3& b = m.points[m.faceVertexIndices[cage.authoredCorner(f, (k + 1) % n)]];
        sum += glm::vec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
    const float len = glm::length(sum);
    return len > 0.0f ? sum / len : glm::vec3(0.0f, 0.0f, 1.0f);
}

bool perPoint(scene::Interpolation i) {
    return i == scene::Interpolation::Vertex || i == scene::Interpolation::Varying ||
           i == scene::Interpolation::Constant;
}

}  // namespace

scene::TriangleMesh triangulateCage(const Cage& cage, const RefineOptions& options) {
    const scene::Mesh& m = *cage.mesh;
    scene::TriangleMesh out;
    out.doubleSided = m.doubleSided;
    if (cage.numFaces == 0) return out;

    const std::vector<Attribute> attrs = usableAttributes(cage, options, true);
    const Attribute* normals = nullptr;
    bool splits = false;
    for (const Attribute& a : attrs) {
        if (a.slot == Slot::Normal) normals = &a;
        if (!perPoint(a.interpolation)) splits = true;
    }
    const bool faceted = normals == nullptr;
    std::vector<glm::vec3> faceN;
    if (faceted) {
        faceN.resize(cage.numFaces);
        tbb::parallel_for(0, cage.numFaces, [&](int f) { faceN[f] = faceNormal(cage, f); });
    }

    // Output vertex of each oriented corner, and for each output vertex the corner it came from.
    struct Source {
        int face, corner, point;
    };
    std::vector<std::uint32_t> cornerVertex(cage.numCorners);
    std::vector<Source> sources;
    if (!splits && !faceted) {
        sources.resize(cage.numPoints);
        for (int p = 0; p < cage.numPoints; ++p) sources[p] = {0, 0, p};
        for (int f = 0; f < cage.numFaces; ++f)
            for (int k = 0; k < cage.faceSize(f); ++k)
                cornerVertex[cage.faceStart[f] + k] =
                    static_cast<std::uint32_t>(m.faceVertexIndices[cage.authoredCorner(f, k)]);
    } else {
        auto keyOf = [&](int f, int c, int p) {
            Key key;
            key.fill(-1);
            key[0] = p;
            if (faceted) key[1] = f;
            for (std::size_t i = 0; i < attrs.size(); ++i) key[2 + i] = attrs[i].valueIndex(attrs[i].element(f, c, p));
            return key;
        };
        std::unordered_map<Key, std::uint32_t, KeyHash> vertexOf;  // shared across faces (not faceted)
        std::vector<Key> faceKeys;  // faceted: keys name their face, so only a face's own corners match
        if (!faceted) vertexOf.reserve(static_cast<std::size_t>(cage.numCorners));
        sources.reserve(static_cast<std::size_t>(faceted ? cage.numCorners : cage.numPoints));
        for (int f = 0; f < cage.numFaces; ++f) {
            const std::uint32_t faceFirst = static_cast<std::uint32_t>(sources.size());
            faceKeys.clear();
            for (int k = 0; k < cage.faceSize(f); ++k) {
                const int c = cage.authoredCorner(f, k);
                const int p = m.faceVertexIndices[c];
                const Key key = keyOf(f, c, p);
                std::uint32_t v = static_cast<std::uint32_t>(sources.size());
                if (faceted) {
                    auto same = std::find(faceKeys.begin(), faceKeys.end(), key);
                    if (same != faceKeys.end()) v = faceFirst + std::uint32_t(same - faceKeys.begin());
                } else if (auto [it, inserted] = vertexOf.try_emplace(key, v); !inserted) {
                    v = it->second;
                }
                if (v == sources.size()) {
                    sources.push_back({f, c, p});
                    if (faceted) faceKeys.push_back(key);
                }
                cornerVertex[cage.faceStart[f] + k] = v;
            }
        }
    }

    const std::size_t nv = sources.size();
    out.positions.resize(nv);
    out.normals.resize(nv);
    bool hasColor = false, hasUv = false, hasTangent = false;
    for (const Attribute& a : attrs) {
        hasColor |= a.slot == Slot::Color || a.slot == Slot::Opacity;
        hasUv |= a.slot == Slot::Uv;
        hasTangent |= a.slot == Slot::Tangent;
    }
    if (hasUv) out.uvs.resize(nv);
    if (hasColor) out.colors.assign(nv, glm::vec4(1.0f));
    const bool copyTangents = hasTangent && options.wantTangents;
    if (copyTangents) out.tangents.resize(nv);
    tbb::parallel_for(std::size_t(0), nv, [&](std::size_t v) {
        const Source& s = sources[v];
        out.positions[v] = m.points[s.point];
        if (faceted) out.normals[v] = faceN[s.face];
        for (const Attribute& a : attrs) {
            const float* r = a.row(a.valueIndex(a.element(s.face, s.corner, s.point)));
            switch (a.slot) {
                case Slot::Uv: out.uvs[v] = glm::vec2(r[0], r[1]); break;
                case Slot::Color: out.colors[v] = glm::vec4(r[0], r[1], r[2], out.colors[v].w); break;
                case Slot::Opacity: out.colors[v].w = r[0]; break;
                case Slot::Normal: {
                    const glm::vec3 n(r[0], r[1], r[2]);
                    const float len = glm::length(n);
                    out.normals[v] = len > 0.0f && std::isfinite(len) ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
                    break;
                }
                case Slot::Tangent:
                    if (copyTangents) out.tangents[v] = glm::vec4(r[0], r[1], r[2], r[3] < 0.0f ? -1.0f : 1.0f);
                    break;
            }
        }
    });

    std::vector<int> trianglesPerFace(cage.numFaces);
    for (int f = 0; f < cage.numFaces; ++f) trianglesPerFace[f] = cage.faceSize(f) - 2;
    const std::vector<std::uint32_t> first = layoutTriangles(faceMaterials(cage, options), trianglesPerFace, out);
    tbb::parallel_for(0, cage.numFaces, [&](int f) {
        std::uint32_t* dst = out.indices.data() + std::size_t(first[f]) * 3;
        const std::uint32_t* corner = cornerVertex.data() + cage.faceStart[f];
        for (int t = 0; t < trianglesPerFace[f]; ++t) {
            *dst++ = corner[0];
            *dst++ = corner[t + 1];
            *dst++ = corner[t + 2];
        }
    });
    compactVertices(out);
    if (options.wantTangents && !copyTangents) computeTangents(out);
    return out;
}

}  // namespace heliograph::subdivide::detail
