// The draw list: one draw per instance and material range of a refined mesh, with the material
// each range binds (resolved as USD binds it), what its pipeline reads, the order a frame draws
// them in, each draw's uniforms, and which of its triangles a frame's eye can see (back-face
// cluster culling, backface_clusters.h).
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <map>
#include <string>
#include <vector>

#include "formats/scene.h"
#include "shaders/render/render_interface.h"
#include "stages/render/backface_clusters.h"
#include "stages/render/gpu_scene.h"
#include "stages/render/turntable.h"
#include "stages/render/visibility_pass.h"

namespace heliograph::render {

// The scene's materials, then the default one, drawn where a range binds none.
struct MaterialTable {
    std::vector<scene::Material> materials;
    int fallback() const { return int(materials.size()) - 1; }
    // A range's own binding, else its instance's (inherited from an ancestor), else the default.
    int resolve(int rangeMaterial, int instanceMaterial) const;
};
MaterialTable materialTable(const scene::Scene& scene);

// How a draw's vertex colours enter its base colour (DrawUniforms::flags.x).
enum class VertexColors { None = 0, Multiply = 1, Replace = 2 };
// The material's rule (scene::Material::vertexColor) for a mesh with colours; the default
// material's surface is the colours themselves (USD's displayColor fallback).
VertexColors vertexColorsOf(const scene::Material& material, bool fallbackMaterial, bool meshHasColors);

struct Draw {
    int mesh = -1;            // index into Scene::meshes (and UploadedScene's meshes)
    std::uint32_t range = 0;  // the mesh's material range
    int material = 0;         // index into the MaterialTable
    glm::dmat4 world{1.0};
    VertexColors vertexColors = VertexColors::None;
    bool doubleSided = false;
    bool blended = false;
    bool masked = false;              // alpha mask: the shadow pass cuts the cutout out too
    int features = FEATURE_ALL;       // the attributes its pipeline reads (FEATURE_* bits)
    std::uint64_t firstTriangle = 0;  // visibility buffer id of its first triangle
};

// A mirroring transform reverses the winding of every triangle.
bool mirrored(const Draw& draw);

// Draws of every instance of an uploaded mesh, range by range (holes and empty ranges skipped),
// their triangles numbered on from draw to draw for the visibility buffer.
std::vector<Draw> buildDraws(const scene::Scene& scene, const MaterialTable& materials,
                             const std::map<int, GpuMesh>& meshes);
std::uint64_t triangleCount(const std::vector<Draw>& draws, const std::map<int, GpuMesh>& meshes);

// The FEATURE_* bits of a draw whose material has the textures `presentTextures` (bit per TEX_*).
int drawFeatures(VertexColors vertexColors, int presentTextures);

// Why these draws must be shaded forward, or "" when the visibility buffer can render them.
std::string forwardReason(const std::vector<Draw>& draws, std::uint64_t triangles, const RenderSettings& settings);

// A frame's order: opaque draws as listed, then blended ones far to near (by bounds centre).
std::vector<std::size_t> drawOrder(const std::vector<Draw>& draws, const std::map<int, GpuMesh>& meshes,
                                   const glm::dmat4& objectSpin, const glm::dmat4& view);

gpu_layout::DrawUniforms drawUniforms(const Draw& draw, const GpuMesh& mesh, const glm::dmat4& objectSpin);

// What back-face cluster culling needs of a frame: a perspective eye (an orthographic camera
// keeps every cluster) and the object's spin.
struct ClusterCulling {
    bool enabled = false;
    glm::dvec3 eye{0.0};  // world space
    glm::dmat4 objectSpin{1.0};
};
// The runs of the draw's triangles that can face the eye (all of them for double-sided draws).
std::vector<TriangleRun> visibleRuns(const Draw& draw, const GpuMesh& mesh, const ClusterCulling& culling);

// The screen rectangle of each material's draws this frame: its shading dispatch covers only
// those pixels.
std::vector<MaterialRegion> materialRegions(const std::vector<Draw>& draws, const std::map<int, GpuMesh>& meshes,
                                            const glm::dmat4& viewProj, const glm::dmat4& objectSpin,
                                            std::uint32_t width, std::uint32_t height);

}  // namespace heliograph::render
