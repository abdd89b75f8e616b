// The scene's descriptor sets and uniform buffers: set 0 frame, 1 draw (one dynamic slot per
// draw), 2 lights, and one set 3 per material (its six texture slots, the shadow map, the
// environment's cubes and LUT, its MaterialUniforms). Textures decode here, so the draws'
// features (what their pipelines read) are settled here too.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "pipeline/gpu/buffer.h"
#include "stages/environment/environment.h"
#include "stages/render/attachments.h"
#include "stages/render/draw_list.h"
#include "stages/render/render_device.h"

namespace heliograph::render {

struct SceneSets {
    std::shared_ptr<const gpu::Device> device;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VkDescriptorSet frame = VK_NULL_HANDLE, draw = VK_NULL_HANDLE, lights = VK_NULL_HANDLE;
    std::vector<VkDescriptorSet> materials;  // by MaterialTable index; the default one last
    std::unique_ptr<gpu::Buffer> frameUbo, lightsUbo, drawUbo, materialUbo;
    VkDeviceSize drawStride = 0, materialStride = 0;
    // The environment the material sets point at, kept alive while they do (the consumer holds
    // the reference, as the seed learned); null with `environmentWritten`: the black cube.
    EnvironmentPtr environment;
    bool environmentWritten = false;

    SceneSets() = default;
    ~SceneSets();
    SceneSets(const SceneSets&) = delete;
    SceneSets& operator=(const SceneSets&) = delete;
};

// Creates the sets of a scene's materials and draws (with `shadowMap` bound in every material
// set), decodes the textures of the materials some draw uses (a missing or unreadable one falls
// back to its factor with a warning appended) and sets each draw's features from them. The
// environment slots start out black.
std::unique_ptr<SceneSets> createSceneSets(RenderDevice& device, const MaterialTable& materials,
                                           std::vector<Draw>& draws, const Attachment& shadowMap,
                                           std::vector<std::string>& warnings);

// Points every material set at `env`'s cubes and LUT (or black when null); nothing to do when
// they already do.
void bindEnvironment(const RenderDevice& device, SceneSets& sets, const EnvironmentPtr& env);

}  // namespace heliograph::render
