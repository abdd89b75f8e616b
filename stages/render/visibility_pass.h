// The visibility-buffer path of the main pass. On lavapipe the forward pass shades every 4x4
// block a triangle touches (16 fragment invocations for a triangle of a pixel or two, each with
// the whole PBR shader); here the rasteriser only stores, per sample, which triangle covers it
// (visibility.frag, main_pass.h), and a compute pass (visibility_shade.glsl) shades each
// distinct triangle surface of each pixel once with the same shading.glsl. On the issue-4
// benchmark (590k triangles at 1024^2, 4x MSAA) that is 346 against 449 ms a frame on lavapipe
// (measured interleaved).
//
// When it runs (chooseMainPass): no blended draws (they need the shaded colour under them in
// the multisampled target), at most VIS_MAX_TRIANGLES triangles, a device with gl_PrimitiveID
// in fragment shaders and the sample count for R32_SFLOAT attachments; otherwise the forward
// pass renders the same image.
#pragma once

#include <glm/glm.hpp>

#include <string>
#include <vector>

#include "pipeline/gpu/buffer.h"
#include "stages/render/attachments.h"
#include "stages/render/gpu_scene.h"
#include "stages/render/pipelines.h"

namespace heliograph::render {

// A region of the target, in pixels (row 0 at the top).
struct PixelRect {
    std::int32_t x = 0, y = 0, width = 0, height = 0;
    bool empty() const { return width <= 0 || height <= 0; }
};

// The pixels a box (object-space corners lo, hi under clipFromObject) can cover, with a pixel's
// margin, clipped to the target; the whole target when part of the box is behind the eye.
PixelRect projectedRect(const glm::dmat4& clipFromObject, const glm::dvec3& lo, const glm::dvec3& hi,
                        std::uint32_t width, std::uint32_t height);
PixelRect unite(const PixelRect& a, const PixelRect& b);

// Empty when the device can run this path at `samples`, else why not (for the JSON summary).
std::string visibilityUnsupportedReason(const gpu::Device& device, VkSampleCountFlagBits samples);

// Points the shading set at this frame's ids and output, the draw uniforms and the scene's
// shared geometry (the set must not be in use: frames are recorded one at a time).
struct VisibilityInputs {
    const Attachment& ids;
    const Attachment& resolved;
    const gpu::Buffer& drawUniforms;
    const MeshBuffers& geometry;
};
void writeVisibilitySet(const gpu::Device& device, VkDescriptorSet set, VkSampler idsSampler,
                        const VisibilityInputs& inputs);

// A material's share of the shading: the pixels its draws can cover and what they read.
struct MaterialRegion {
    int material = 0;
    int features = 0;  // FEATURE_* bits its draws read
    PixelRect rect;
};

// Shading, after the raster pass has filled the ids: the first material's dispatch covers the
// whole target (background included), then one dispatch per further material over its
// rectangle. Sets 0 frame, 1 visibilitySet, 2 lights; materialSets[m] is set 3.
struct VisibilityShading {
    VkDescriptorSet frameSet, visibilitySet, lightsSet;
    const std::vector<VkDescriptorSet>& materialSets;
    std::uint32_t drawCount;
    VkDeviceSize drawStride;
    VkSampleCountFlagBits samples;
    std::uint32_t width, height;
};
void recordVisibilityShading(VkCommandBuffer cmd, RenderPipelines& pipelines, const VisibilityShading& shading,
                             const std::vector<MaterialRegion>& regions);

}  // namespace heliograph::render
