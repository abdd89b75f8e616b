// The visibility-buffer path of the main pass. On lavapipe the forward pass shades every 4x4
// block a triangle touches (16 fragment invocations for a triangle of a pixel or two, each with
// the whole PBR shader); here the rasteriser only stores, per sample, which triangle covers it
// (visibility.frag), and a compute pass (visibility_shade.glsl) shades each distinct triangle
// surface of each pixel once with the same shading.glsl. On the issue-4 benchmark (590k triangles at
// 1024^2, 4x MSAA) that is 346 against 449 ms a frame on lavapipe (measured interleaved).
//
// When it runs (TurntableRenderer decides; mainPass() says which ran and why): no blended draws
// (they need the shaded colour under them in the multisampled target), at most
// VIS_MAX_TRIANGLES triangles, a device with gl_PrimitiveID in fragment shaders and the sample
// count for R32_SFLOAT attachments; otherwise the forward pass renders the same image.
#pragma once

#include <glm/glm.hpp>

#include <memory>
#include <string>
#include <vector>

#include "pipeline/gpu/buffer.h"
#include "stages/render/attachments.h"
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

class VisibilityPass {
public:
    VisibilityPass(std::shared_ptr<const gpu::Device> device, RenderPipelines& pipelines);
    ~VisibilityPass();
    VisibilityPass(const VisibilityPass&) = delete;
    VisibilityPass& operator=(const VisibilityPass&) = delete;

    // Empty when the device can run this path at `samples`, else why not (for the JSON summary).
    static std::string unsupportedReason(const gpu::Device& device, VkSampleCountFlagBits samples);

    // The per-sample id target for `resolved`'s size; the shading set over the scene's shared
    // geometry buffers and the draw uniforms. Call again whenever any of them is replaced.
    void bind(const Attachment& resolved, VkSampleCountFlagBits samples, const gpu::Buffer& drawUniforms,
              const gpu::Buffer& indices, const gpu::Buffer& positions, const gpu::Buffer& attributes);

    const Attachment& ids() const { return *ids_; }

    // Shading, after the raster pass has filled ids(): the background pass, then one dispatch
    // per material over its rectangle. Sets 0, 2 are bound here; materialSets[m] is set 3.
    struct MaterialRegion {
        int material = 0;
        int features = 0;  // FEATURE_* bits its draws read
        PixelRect rect;
    };
    void recordShading(VkCommandBuffer cmd, VkDescriptorSet frameSet, VkDescriptorSet lightsSet,
                       const std::vector<VkDescriptorSet>& materialSets, const std::vector<MaterialRegion>& regions,
                       std::uint32_t drawCount, VkDeviceSize drawStride);

private:
    std::shared_ptr<const gpu::Device> device_;
    RenderPipelines& pipelines_;
    std::unique_ptr<Attachment> ids_;
    VkSampleCountFlagBits samples_ = VK_SAMPLE_COUNT_1_BIT;
    std::uint32_t width_ = 0, height_ = 0;
    VkSampler sampler_ = VK_NULL_HANDLE;
    VkDescriptorPool pool_ = VK_NULL_HANDLE;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
};

}  // namespace heliograph::render
