// Scene upload: every drawn mesh refined at the settings' complexity (with tangents where a
// normal map is bound) into one set of GPU buffers, coarser shadow casters where the shadow map
// cannot tell them apart (shadow_casters.h), and the draw list over them. What frames need of
// the scene model afterwards (cameras, lights, up axis, bounds) is kept beside it, so no frame
// rebuilds a Scene.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "formats/scene.h"
#include "stages/render/draw_list.h"
#include "stages/render/gpu_scene.h"
#include "stages/render/turntable.h"
#include "stages/render/view_setup.h"

namespace heliograph::render {

struct UploadedScene {
    SceneCameras cameras;  // cameras, up axis and source path, as chooseCamera reads them
    std::vector<scene::Light> lights;
    SceneSphere sphere;
    MaterialTable materials;
    std::map<int, GpuMesh> meshes;         // drawn meshes by Scene::meshes index
    std::map<int, GpuMesh> shadowCasters;  // coarser stand-ins in the shadow pass, same ranges
    MeshBuffers buffers;                   // the buffers every mesh of `meshes` lives in (never null)
    std::vector<Draw> draws;
    std::string forwardReason;  // why the scene must shade forward ("" when it need not)
    std::vector<std::string> warnings;
};

// Refines and uploads; draws get their features later, once the material sets know which
// textures decoded. `shadowMapSize` fixes the caster tolerance. InputError for a --camera that
// names no camera.
UploadedScene uploadScene(const std::shared_ptr<const gpu::Device>& device, const scene::Scene& scene,
                          const RenderSettings& settings, std::uint32_t shadowMapSize);

}  // namespace heliograph::render
