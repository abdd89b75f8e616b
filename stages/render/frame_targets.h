// The images and buffers a frame renders into, kept while size, sample count and main pass stay
// the same: the resolved linear target (RGBA32F, single-sampled: the forward pass resolves into
// it, the visibility shading writes it), the multisampled colour (forward with MSAA only), the
// multisampled depth, the visibility buffer's per-sample ids (visibility only), the display
// pass's RGBA8 output and the linear readback (for frames that keep it).
#pragma once

#include <memory>

#include "pipeline/gpu/buffer.h"
#include "stages/render/attachments.h"
#include "stages/render/render_device.h"
#include "stages/render/turntable.h"

namespace heliograph::render {

struct FrameTargets {
    std::uint32_t width = 0, height = 0;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    MainPass pass = MainPass::Visibility;
    std::unique_ptr<Attachment> resolved, msaaColor, depth, ids;
    std::unique_ptr<gpu::Buffer> readback;  // RGBA32F, row 0 at the top
    std::unique_ptr<gpu::Buffer> display;   // RGBA8 sRGB, straight alpha
    VkDescriptorSet displaySet = VK_NULL_HANDLE;
};

// Makes `targets` fit (a no-op when they already do).
void ensureTargets(RenderDevice& device, FrameTargets& targets, std::uint32_t width, std::uint32_t height,
                   VkSampleCountFlagBits samples, MainPass pass);

}  // namespace heliograph::render
