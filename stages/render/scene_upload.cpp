#include "stages/render/scene_upload.h"

#include "stages/render/frame_data.h"
#include "stages/render/shadow_casters.h"
#include "stages/subdivide/refine.h"

namespace heliograph::render {

namespace {

// The meshes some instance draws, each with whether a material it draws with has a normal map
// (the mesh is then refined with tangents).
std::map<int, bool> drawnMeshes(const scene::Scene& scene, const MaterialTable& table) {
    std::map<int, bool> wantTangents;
    for (const auto& inst : scene.instances) {
        if (inst.mesh < 0 || inst.mesh >= int(scene.meshes.size())) continue;
        const scene::Mesh& mesh = scene.meshes[inst.mesh];
        bool normalMap = table.materials[table.resolve(mesh.material, inst.materialOverride)].normalTexture.valid();
        for (const auto& s : mesh.subsets) {
            const int m = table.resolve(s.material >= 0 ? s.material : mesh.material, inst.materialOverride);
            normalMap |= table.materials[m].normalTexture.valid();
        }
        wantTangents[inst.mesh] = wantTangents[inst.mesh] || normalMap;
    }
    return wantTangents;
}

struct RefinedMeshes {
    std::vector<int> index;  // Scene::meshes index of each
    std::vector<scene::TriangleMesh> meshes;
    std::map<int, GpuMesh> shadowCasters;
};

RefinedMeshes refineMeshes(const std::shared_ptr<const gpu::Device>& device, const scene::Scene& scene,
                           const MaterialTable& table, const RenderSettings& settings,
                           const std::map<int, double>* casterTolerance, std::vector<std::string>& warnings) {
    RefinedMeshes out;
    for (const auto& [index, tangents] : drawnMeshes(scene, table)) {
        const subdivide::RefineOptions opts{
            .wantTangents = tangents, .source = scene.sourcePath, .warnings = &warnings};
        scene::TriangleMesh tri = subdivide::refineMesh(scene.meshes[index], settings.complexity, opts);
        if (tangents && tri.tangents.empty() && !tri.uvs.empty()) subdivide::computeTangents(tri);
        if (tri.indices.empty()) continue;
        const std::size_t ranges = tri.ranges.size();
        out.index.push_back(index);
        out.meshes.push_back(std::move(tri));
        if (!casterTolerance) continue;
        auto caster = coarserShadowCaster(scene.meshes[index], settings.complexity, casterTolerance->at(index), opts);
        if (caster && caster->ranges.size() == ranges)
            out.shadowCasters.emplace(index, uploadMesh(device, std::move(*caster)));
    }
    return out;
}

}  // namespace

UploadedScene uploadScene(const std::shared_ptr<const gpu::Device>& device, const scene::Scene& scene,
                          const RenderSettings& settings, std::uint32_t shadowMapSize) {
    UploadedScene u;
    u.cameras = sceneCameras(scene);
    u.lights = scene.lights;
    u.sphere = sceneSphere(scene);
    chooseCamera(u.cameras, settings, u.sphere);  // InputError now for a bad --camera, not at frame 0
    u.materials = materialTable(scene);

    // Whether any light casts a shadow (the key light's direction does not change that).
    const LightSetup lightCheck = buildLights(u.lights, settings, glm::dvec3(0, 1, 0));
    const bool coarseCasters = settings.coarseShadowCasters && lightCheck.shadowedDirection;
    const std::map<int, double> tolerance = casterTolerances(scene, u.sphere.radius, shadowMapSize);
    RefinedMeshes refined =
        refineMeshes(device, scene, u.materials, settings, coarseCasters ? &tolerance : nullptr, u.warnings);
    u.warnings.insert(u.warnings.end(), lightCheck.warnings.begin(), lightCheck.warnings.end());
    u.shadowCasters = std::move(refined.shadowCasters);

    // Every drawn mesh in one set of buffers, readable by the visibility buffer's shading.
    UploadedMeshes uploaded = uploadMeshes(device, std::move(refined.meshes), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    u.buffers = uploaded.buffers;
    for (std::size_t k = 0; k < uploaded.meshes.size(); ++k)
        u.meshes.emplace(refined.index[k], std::move(uploaded.meshes[k]));

    u.draws = buildDraws(scene, u.materials, u.meshes);
    if (u.draws.empty())
        u.warnings.push_back("the scene has nothing to draw (no mesh with faces); the frames show the background only");
    u.forwardReason = forwardReason(u.draws, triangleCount(u.draws, u.meshes), settings);
    return u;
}

}  // namespace heliograph::render
