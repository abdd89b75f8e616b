// The frame loop: what frame i of the turntable is (camera, spins, lights, shadow projection:
// computed from the index and settings and passed down, never kept), its uniforms, and its
// recording: shadow map, main pass (visibility or forward), display encode, readback.
#pragma once

#include <glm/glm.hpp>
#include <memory>

#include "shaders/render/render_interface.h"
#include "stages/environment/environment.h"
#include "stages/render/draw_list.h"
#include "stages/render/frame_data.h"
#include "stages/render/frame_targets.h"
#include "stages/render/material_sets.h"
#include "stages/render/render_device.h"
#include "stages/render/scene_upload.h"
#include "stages/render/shadow_pass.h"
#include "stages/render/turntable.h"
#include "stages/render/view_setup.h"

namespace heliograph::render {

// A scene ready to render: uploaded, with its descriptor sets and shadow map.
struct PreparedScene {
    UploadedScene scene;
    ShadowMap shadow;
    std::unique_ptr<SceneSets> sets;
};
std::unique_ptr<PreparedScene> prepareScene(RenderDevice& device, const scene::Scene& scene,
                                            const RenderSettings& settings);

// Frame i of n, as the turntable turns it.
struct FrameSetup {
    ViewSetup view;
    glm::dmat4 viewProj{1.0};
    glm::dmat4 objectSpin{1.0};
    glm::dmat3 envToWorld{1.0};
    LightSetup lights;
    bool shadowPass = false;  // a light casts a shadow and something is drawn
    glm::dmat4 lightViewProj{1.0};
    ClusterCulling culling;
};
FrameSetup frameSetup(const UploadedScene& scene, std::uint32_t index, const RenderSettings& settings);

// BACKGROUND_*: transparent, a flat colour (also where there is no environment), or the environment.
int backgroundMode(const RenderSettings& settings, bool haveEnvironment);

gpu_layout::FrameUniforms frameUniforms(const FrameSetup& frame, const RenderSettings& settings, const Environment* env,
                                        const SceneSphere& sphere, std::uint32_t shadowMapSize);

// Which main pass renders the scene at `samples` on this device, and why not the visibility buffer.
MainPassChoice chooseMainPass(const gpu::Device& device, const UploadedScene& scene, VkSampleCountFlagBits samples);

// Renders frame `index` into `targets` (made to fit) and reads it back.
RenderedFrame renderFrame(RenderDevice& device, PreparedScene& scene, FrameTargets& targets, std::uint32_t index,
                          const RenderSettings& settings, const EnvironmentPtr& env, bool keepLinear);

}  // namespace heliograph::render
