#include "stages/render/frame_targets.h"

namespace heliograph::render {

void ensureTargets(RenderDevice& r, FrameTargets& t, std::uint32_t width, std::uint32_t height,
                   VkSampleCountFlagBits samples, MainPass pass) {
    if (t.resolved && t.width == width && t.height == height && t.samples == samples && t.pass == pass) return;
    t = FrameTargets{.width = width, .height = height, .samples = samples, .pass = pass};
    const auto& device = r.device;
    t.resolved = std::make_unique<Attachment>(
        device, width, height, kColorFormat, VK_SAMPLE_COUNT_1_BIT,
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_STORAGE_BIT);
    if (pass == MainPass::Forward && samples != VK_SAMPLE_COUNT_1_BIT)
        t.msaaColor =
            std::make_unique<Attachment>(device, width, height, kColorFormat, samples,
                                         VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT);
    if (pass == MainPass::Visibility)
        t.ids = std::make_unique<Attachment>(device, width, height, kVisibilityFormat, samples,
                                             VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT);
    t.depth = std::make_unique<Attachment>(device, width, height, kDepthFormat, samples,
                                           VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);
    t.readback =
        std::make_unique<gpu::Buffer>(device, VkDeviceSize(width) * height * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    t.display =
        std::make_unique<gpu::Buffer>(device, VkDeviceSize(width) * height * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    r.display->resetSets();
    gpu::DescriptorWrite table{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER};
    table.buffer = r.srgbTable->handle();
    t.displaySet = r.display->makeSet({gpu::DescriptorWrite::storageImage(t.resolved->view),
                                       gpu::DescriptorWrite::storageBuffer(t.display->handle()), table});
}

}  // namespace heliograph::render
