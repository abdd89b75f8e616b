#include "stages/subdivide/cage.h"

#include "pipeline/core/error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace heliograph::subdivide::detail {

namespace {

std::string locationOf(const scene::Mesh& mesh, const RefineOptions& options) {
    return options.source.empty() ? mesh.name : options.source;
}

std::string prefixed(const scene::Mesh& mesh, const RefineOptions& options, const std::string& what) {
    return options.source.empty() ? what : "mesh " + mesh.name + ": " + what;
}

const char* interpolationName(scene::Interpolation i) {
    switch (i) {
        case scene::Interpolation::Constant: return "constant";
        case scene::Interpolation::Uniform: return "uniform";
        case scene::Interpolation::Vertex: return "vertex";
        case scene::Interpolation::Varying: return "varying";
        case scene::Interpolation::FaceVarying: return "faceVarying";
    }
    return "?";
}

template <typename T>
void addIfUsable(std::vector<Attribute>& out, const Cage& cage, const RefineOptions& options,
                 const scene::Primvar<T>& pv, Slot slot, const char* name) {
    if (pv.empty()) return;
    std::size_t elements = 0;
    switch (pv.interpolation) {
        case scene::Interpolation::Constant: elements = 1; break;
        case scene::Interpolation::Uniform: elements = static_cast<std::size_t>(cage.numFaces); break;
        case scene::Interpolation::Vertex:
        case scene::Interpolation::Varying: elements = static_cast<std::size_t>(cage.numPoints); break;
        case scene::Interpolation::FaceVarying: elements = static_cast<std::size_t>(cage.numCorners); break;
    }
    const std::size_t available = pv.indices.empty() ? pv.values.size() : pv.indices.size();
    if (available < elements) {
        warn(*cage.mesh, options,
             std::string(name) + " has " + std::to_string(available) + " " + interpolationName(pv.interpolation) +
                 " elements, needs " + std::to_string(elements) + "; ignored");
        return;
    }
    for (std::size_t i = 0; i < elements && !pv.indices.empty(); ++i) {
        const int v = pv.indices[i];
        if (v < 0 || static_cast<std::size_t>(v) >= pv.values.size()) {
            warn(*cage.mesh, options,
                 std::string(name) + " index " + std::to_string(v) + " is out of range; ignored");
            return;
        }
    }
    Attribute a;
    a.slot = slot;
    a.width = static_cast<int>(sizeof(T) / sizeof(float));
    a.values = reinterpret_cast<const float*>(pv.values.data());
    a.indices = &pv.indices;
    a.interpolation = pv.interpolation;
    out.push_back(a);
}

}  // namespace

void fail(const scene::Mesh& mesh, const RefineOptions& options, const std::string& what) {
    throw InputError(locationOf(mesh, options), prefixed(mesh, options, what));
}

void warn(const scene::Mesh& mesh, const RefineOptions& options, const std::string& what) {
    if (options.warnings) options.warnings->push_back(locationOf(mesh, options) + ": " + prefixed(mesh, options, what));
}

Cage validateCage(const scene::Mesh& mesh, const RefineOptions& options) {
    Cage cage;
    cage.mesh = &mesh;
    cage.flip = mesh.leftHanded;
    if (mesh.points.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()) ||
        mesh.faceVertexCounts.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()) ||
        mesh.faceVertexIndices.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        fail(mesh, options, "mesh is too large");
    cage.numPoints = static_cast<int>(mesh.points.size());
    cage.numFaces = static_cast<int>(mesh.faceVertexCounts.size());
    cage.faceStart.resize(cage.numFaces + 1);
    std::int64_t total = 0;
    for (int f = 0; f < cage.numFaces; ++f) {
        const int n = mesh.faceVertexCounts[f];
        if (n < 3)
            fail(mesh, options, "face " + std::to_string(f) + " has " + std::to_string(n) + " vertices (needs 3 or more)");
        cage.faceStart[f] = static_cast<int>(std::min<std::int64_t>(total, std::numeric_limits<int>::max()));
        total += n;
        if (total > static_cast<std::int64_t>(mesh.faceVertexIndices.size()))
            fail(mesh, options, "faceVertexCounts sum past the " + std::to_string(mesh.faceVertexIndices.size()) +
                                    " faceVertexIndices");
    }
    if (total != static_cast<std::int64_t>(mesh.faceVertexIndices.size()))
        fail(mesh, options, "faceVertexCounts sum to " + std::to_string(total) + " but there are " +
                                std::to_string(mesh.faceVertexIndices.size()) + " faceVertexIndices");
    cage.faceStart[cage.numFaces] = static_cast<int>(total);
    cage.numCorners = static_cast<int>(total);
    for (std::size_t i = 0; i < mesh.faceVertexIndices.size(); ++i) {
        const int v = mesh.faceVertexIndices[i];
        if (v < 0 || v >= cage.numPoints)
            fail(mesh, options, "faceVertexIndices[" + std::to_string(i) + "] = " + std::to_string(v) +
                                    " is out of range (" + std::to_string(cage.numPoints) + " points)");
    }
    for (std::size_t i = 0; i < mesh.points.size(); ++i) {
        const glm::vec3& p = mesh.points[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            fail(mesh, options, "point " + std::to_string(i) + " is not finite");
    }
    return cage;
}

std::vector<Attribute> usableAttributes(const Cage& cage, const RefineOptions& options, bool withNormals) {
    const scene::Mesh& m = *cage.mesh;
    std::vector<Attribute> out;
    addIfUsable(out, cage, options, m.st, Slot::Uv, "st");
    addIfUsable(out, cage, options, m.displayColor, Slot::Color, "displayColor");
    addIfUsable(out, cage, options, m.displayOpacity, Slot::Opacity, "displayOpacity");
    if (withNormals) {
        addIfUsable(out, cage, options, m.normals, Slot::Normal, "normals");
        addIfUsable(out, cage, options, m.tangents, Slot::Tangent, "tangents");
    }
    return out;
}

std::vector<int> faceMaterials(const Cage& cage, const RefineOptions& options) {
    const scene::Mesh& m = *cage.mesh;
    std::vector<int> material(cage.numFaces, m.material);
    for (const scene::GeomSubset& s : m.subsets) {
        const int mat = s.material >= 0 ? s.material : m.material;
        for (int f : s.faceIndices) {
            if (f < 0 || f >= cage.numFaces) {
                warn(m, options, "subset " + s.name + " names face " + std::to_string(f) + ", which does not exist");
                continue;
            }
            material[f] = mat;
        }
    }
    return material;
}

std::vector<std::uint32_t> layoutTriangles(const std::vector<int>& material, const std::vector<int>& trianglesPerFace,
                                           scene::TriangleMesh& out) {
    // Counting sort by material keeps faces in their authored order inside each range, so a
    // single-material mesh keeps its triangles exactly in face order.
    std::map<int, std::uint64_t> trianglesOf;
    for (std::size_t f = 0; f < material.size(); ++f)
        if (material[f] >= -1) trianglesOf[material[f]] += static_cast<std::uint64_t>(trianglesPerFace[f]);
    std::map<int, std::uint64_t> next;
    std::uint64_t total = 0;
    out.ranges.clear();
    for (const auto& [mat, count] : trianglesOf) {
        if (count == 0) continue;
        next[mat] = total;
        scene::TriangleMesh::Range r;
        r.firstIndex = static_cast<std::uint32_t>(total * 3);
        r.indexCount = static_cast<std::uint32_t>(count * 3);
        r.material = mat;
        out.ranges.push_back(r);
        total += count;
    }
    std::vector<std::uint32_t> first(material.size(), UINT32_MAX);
    if (out.ranges.size() == 1) {
        std::uint64_t t = 0;
        for (std::size_t f = 0; f < material.size(); ++f) {
            if (material[f] < -1) continue;
            first[f] = static_cast<std::uint32_t>(t);
            t += static_cast<std::uint64_t>(trianglesPerFace[f]);
        }
    } else {
        for (std::size_t f = 0; f < material.size(); ++f) {
            if (material[f] < -1) continue;
            std::uint64_t& n = next[material[f]];
            first[f] = static_cast<std::uint32_t>(n);
            n += static_cast<std::uint64_t>(trianglesPerFace[f]);
        }
    }
    out.indices.resize(total * 3);
    return first;
}

void compactVertices(scene::TriangleMesh& mesh) {
    const std::size_t n = mesh.positions.size();
    std::vector<std::uint32_t> remap(n, UINT32_MAX);
    for (std::uint32_t i : mesh.indices) remap[i] = 0;
    std::uint32_t next = 0;
    for (std::uint32_t& r : remap)
        if (r == 0) r = next++;
    if (next == n) return;  // every vertex is used: keep the order as it is
    for (std::uint32_t& i : mesh.indices) i = remap[i];
    auto apply = [&](auto& v) {
        if (v.empty()) return;
        std::remove_reference_t<decltype(v)> out(next);
        for (std::size_t i = 0; i < n; ++i)
            if (remap[i] != UINT32_MAX) out[remap[i]] = v[i];
        v.swap(out);
    };
    apply(mesh.positions);
    apply(mesh.normals);
    apply(mesh.uvs);
    apply(mesh.tangents);
    apply(mesh.colors);
}

}  // namespace heliograph::subdivide::detail
