// Subdivide: turn an authored polygonal cage (scene::Mesh) into render-ready triangles
// (scene::TriangleMesh). Smooth schemes go through OpenSubdiv's Far API with the USD subdivision
// tags mapped as pxOsd maps them; scheme None is fan-triangulated with its authored normals.
#pragma once

#include "formats/scene.h"

#include <string>
#include <string_view>
#include <vector>

namespace heliograph::subdivide {

struct RefineOptions {
    bool wantTangents = false;     // fill TriangleMesh::tangents (authored ones for scheme None)
    bool limitPositions = true;    // smooth schemes: place points and UVs on the limit surface
    std::string source;            // file named by InputError; empty: the mesh name alone
    std::vector<std::string>* warnings = nullptr;  // non-fatal findings appended here, if given
};

// usdrecord's --complexity: low 0, medium 1, high 2, veryhigh 3. InputError on anything else.
int complexityLevel(std::string_view name);

// Refines `cage` uniformly `level` times (0..8) and triangulates it.
//  cage:    the authored mesh; bad topology throws InputError naming the mesh
//  level:   refinement level; 0 keeps the cage's faces (still projected to the limit)
//  options: tangents, limit projection, where errors point, warning sink
scene::TriangleMesh refineMesh(const scene::Mesh& cage, int level, const RefineOptions& options = {});

// Per-vertex MikkTSpace-compatible tangents (xyz, w = bitangent sign; tangents.cpp). A vertex
// whose triangles map uvs with both orientations is split (positions, normals, uvs and colours
// grow, indices are rewritten). Leaves `mesh.tangents` empty without uvs.
void computeTangents(scene::TriangleMesh& mesh);

}  // namespace heliograph::subdivide
