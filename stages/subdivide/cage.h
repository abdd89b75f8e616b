// What both triangulation paths share: topology validation, the primvars that survive it, the
// per-face material, and laying triangles out in material ranges.
#pragma once

#include "formats/scene.h"
#include "stages/subdivide/refine.h"

#include <cstdint>
#include <string>
#include <vector>

namespace heliograph::subdivide::detail {

// Throws InputError for `mesh` (optionally at `options.source`).
[[noreturn]] void fail(const scene::Mesh& mesh, const RefineOptions& options, const std::string& what);
void warn(const scene::Mesh& mesh, const RefineOptions& options, const std::string& what);

// The validated cage: face offsets, and the corner order after the leftHanded flip.
struct Cage {
    const scene::Mesh* mesh = nullptr;
    int numFaces = 0;
    int numCorners = 0;
    int numPoints = 0;
    std::vector<int> faceStart;  // numFaces + 1 offsets into faceVertexIndices
    bool flip = false;           // leftHanded: corner k of a face reads authored corner n - k
    // The authored corner that oriented corner k of face f reads (v0, vn-1, ..., v1 when flipped).
    int authoredCorner(int f, int k) const {
        const int n = faceStart[f + 1] - faceStart[f];
        return faceStart[f] + ((flip && k > 0) ? n - k : k);
    }
    int faceSize(int f) const { return faceStart[f + 1] - faceStart[f]; }
};

// Counts >= 3 summing to the index count, indices in range, finite points. Throws otherwise.
Cage validateCage(const scene::Mesh& mesh, const RefineOptions& options);

enum class Slot { Uv, Color, Opacity, Normal, Tangent };

// A primvar that passed validation, seen as rows of `width` floats.
struct Attribute {
    Slot slot;
    int width = 0;
    const float* values = nullptr;
    const std::vector<int>* indices = nullptr;  // empty vector: values used directly
    scene::Interpolation interpolation = scene::Interpolation::Vertex;
    // Which element an oriented corner (face f, authored corner c, point p) reads.
    int element(int f, int c, int p) const {
        switch (interpolation) {
            case scene::Interpolation::Constant: return 0;
            case scene::Interpolation::Uniform: return f;
            case scene::Interpolation::Vertex:
            case scene::Interpolation::Varying: return p;
            case scene::Interpolation::FaceVarying: return c;
        }
        return 0;
    }
    int valueIndex(int element) const { return indices->empty() ? element : (*indices)[element]; }
    const float* row(int valueIndex) const { return values + static_cast<std::size_t>(valueIndex) * width; }
};

// uv, displayColor, displayOpacity and (when asked) normals and tangents, each checked against
// its interpolation's element count; a primvar that does not fit is dropped with a warning, as
// Hydra drops it.
std::vector<Attribute> usableAttributes(const Cage& cage, const RefineOptions& options, bool withNormals);

// The material each authored face draws with (GeomSubsets override the mesh's own).
std::vector<int> faceMaterials(const Cage& cage, const RefineOptions& options);

// Orders faces by material and fills `out.ranges`. `material[f]` below -1 skips face f (a hole).
// Returns each face's first triangle (UINT32_MAX when skipped) and sizes `out.indices`.
std::vector<std::uint32_t> layoutTriangles(const std::vector<int>& material,
                                           const std::vector<int>& trianglesPerFace,
                                           scene::TriangleMesh& out);

// Drops vertices no triangle uses, keeping the others in order and renumbering indices.
void compactVertices(scene::TriangleMesh& mesh);

}  // namespace heliograph::subdivide::detail

namespace heliograph::subdivide::detail {

// Scheme None: fan triangulation with authored (or faceted) normals.
scene::TriangleMesh triangulateCage(const Cage& cage, const RefineOptions& options);

// Catmull-Clark, Loop, Bilinear through OpenSubdiv.
scene::TriangleMesh refineCage(const Cage& cage, int level, const RefineOptions& options);

}  // namespace heliograph::subdivide::detail
