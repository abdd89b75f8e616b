// The main pass's raster half, both ways: forward (background, then every draw shaded with
// pbr.frag into the multisampled target, resolved) or the visibility buffer's raster pass (per
// sample the id of the triangle in front; visibility_pass.h shades them). Both draw each draw's
// back-face-culled runs of triangles with the same depth test, so they agree on what is seen.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "stages/render/draw_list.h"
#include "stages/render/frame_targets.h"
#include "stages/render/material_sets.h"
#include "stages/render/scene_upload.h"

namespace heliograph::render {

// What a main pass draws this frame, in order, and how it culls.
struct MainPassDraws {
    const UploadedScene& scene;
    const SceneSets& sets;
    const std::vector<std::size_t>& order;
    const ClusterCulling& culling;
};

// Forward: clears to `clear`, draws the environment background first when `background`.
void recordForwardPass(VkCommandBuffer cmd, RenderPipelines& pipelines, const FrameTargets& targets,
                       const MainPassDraws& draws, bool background, const glm::vec4& clear);

// The visibility buffer's raster pass into targets.ids (0 where no triangle is; masked draws cut
// out as forward cuts them); leaves the ids readable by the shading pass.
void recordVisibilityRaster(VkCommandBuffer cmd, RenderPipelines& pipelines, const FrameTargets& targets,
                            const MainPassDraws& draws);

}  // namespace heliograph::render
