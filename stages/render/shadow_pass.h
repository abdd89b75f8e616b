// The shadow pass: the key directional light's depth map over the scene's bounding sphere,
// rendered from the shadow casters (coarser stand-ins where there are any), with alpha-masked
// materials cutting their shadow out where the surface is cut out.
#pragma once

#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <utility>

#include "stages/render/attachments.h"
#include "stages/render/material_sets.h"
#include "stages/render/scene_upload.h"

namespace heliograph::render {

struct ShadowMap {
    std::unique_ptr<Attachment> depth;
    // What the map holds (light view-projection, object spin): it is not re-rendered while both
    // stay put (camera and environment spins), which halves the geometry work a frame on lavapipe.
    std::optional<std::pair<glm::dmat4, glm::dmat4>> contents;
};

// The map's size: RenderSettings::shadowMapSize, or 2 x the larger image side within 512..2048.
std::uint32_t shadowMapSize(const RenderSettings& settings);

// A `size`^2 map cleared to the far plane, so a map never rendered reads "lit".
ShadowMap createShadowMap(const std::shared_ptr<const gpu::Device>& device, std::uint32_t size);

// Renders the map for `lightViewProj` with the object turned by `objectSpin`, unless it holds
// exactly that already.
void recordShadowPass(VkCommandBuffer cmd, const RenderPipelines& pipelines, ShadowMap& map, const UploadedScene& scene,
                      const SceneSets& sets, const glm::dmat4& lightViewProj, const glm::dmat4& objectSpin);

}  // namespace heliograph::render
