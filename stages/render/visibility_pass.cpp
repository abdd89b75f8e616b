#include "stages/render/visibility_pass.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "pipeline/gpu/compute.h"
#include "pipeline/gpu/vk_check.h"
#include "shaders/render/render_interface.h"

namespace heliograph::render {

PixelRect projectedRect(const glm::dmat4& clipFromObject, const glm::dvec3& lo, const glm::dvec3& hi,
                        std::uint32_t width, std::uint32_t height) {
    const PixelRect all{0, 0, std::int32_t(width), std::int32_t(height)};
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (int corner = 0; corner < 8; ++corner) {
        glm::dvec3 p(corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z);
        glm::dvec4 c = clipFromObject * glm::dvec4(p, 1.0);
        if (!(c.w > 1e-9)) return all;  // crosses the eye plane: no finite projection
        // Pixel coordinates as the viewport maps them (row 0 at the top).
        const double px = (c.x / c.w * 0.5 + 0.5) * width, py = (0.5 - c.y / c.w * 0.5) * height;
        x0 = std::min(x0, px), x1 = std::max(x1, px), y0 = std::min(y0, py), y1 = std::max(y1, py);
    }
    PixelRect r;
    r.x = std::int32_t(std::clamp(std::floor(x0) - 1.0, 0.0, double(width)));
    r.y = std::int32_t(std::clamp(std::floor(y0) - 1.0, 0.0, double(height)));
    r.width = std::int32_t(std::clamp(std::ceil(x1) + 1.0, 0.0, double(width))) - r.x;
    r.height = std::int32_t(std::clamp(std::ceil(y1) + 1.0, 0.0, double(height))) - r.y;
    return r;
}

PixelRect unite(const PixelRect& a, const PixelRect& b) {
    if (a.empty()) return b;
    if (b.empty()) return a;
    const std::int32_t x0 = std::min(a.x, b.x), y0 = std::min(a.y, b.y);
    const std::int32_t x1 = std::max(a.x + a.width, b.x + b.width), y1 = std::max(a.y + a.height, b.y + b.height);
    return {x0, y0, x1 - x0, y1 - y0};
}

VisibilityPass::VisibilityPass(std::shared_ptr<const gpu::Device> device, RenderPipelines& pipelines)
    : device_(std::move(device)), pipelines_(pipelines) {
    sampler_ = gpu::createSampler(*device_, VK_FILTER_NEAREST, VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                  VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, 0.0f);
    std::array<VkDescriptorPoolSize, 3> sizes = {VkDescriptorPoolSize{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1},
                                                 VkDescriptorPoolSize{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 4},
                                                 VkDescriptorPoolSize{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1}};
    VkDescriptorPoolCreateInfo pi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pi.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    pi.maxSets = 1;
    pi.poolSizeCount = static_cast<std::uint32_t>(sizes.size());
    pi.pPoolSizes = sizes.data();
    VK_CHECK(vkCreateDescriptorPool(device_->handle(), &pi, nullptr, &pool_));
}

VisibilityPass::~VisibilityPass() {
    vkDestroyDescriptorPool(device_->handle(), pool_, nullptr);
    gpu::destroySampler(*device_, sampler_);
}

std::string VisibilityPass::unsupportedReason(const gpu::Device& device, VkSampleCountFlagBits samples) {
    if (!device.enabledFeatures().geometryShader) return "the device has no gl_PrimitiveID in fragment shaders";
    VkImageFormatProperties p{};
    const VkImageUsageFlags usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
    if (vkGetPhysicalDeviceImageFormatProperties(device.physical(), kVisibilityFormat, VK_IMAGE_TYPE_2D,
                                                 VK_IMAGE_TILING_OPTIMAL, usage, 0, &p) != VK_SUCCESS ||
        !(p.sampleCounts & samples) || !(device.properties().limits.sampledImageColorSampleCounts & samples))
        return "the device cannot sample R32_SFLOAT attachments at this sample count";
    return {};
}

void VisibilityPass::bind(const Attachment& resolved, VkSampleCountFlagBits samples, const gpu::Buffer& drawUniforms,
                          const gpu::Buffer& indices, const gpu::Buffer& positions, const gpu::Buffer& attributes) {
    if (!ids_ || width_ != resolved.width || height_ != resolved.height || samples_ != samples) {
        ids_.reset();
        width_ = resolved.width, height_ = resolved.height, samples_ = samples;
        ids_ = std::make_unique<Attachment>(device_, width_, height_, kVisibilityFormat, samples,
                                            VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT);
    }
    if (set_) VK_CHECK(vkFreeDescriptorSets(device_->handle(), pool_, 1, &set_));
    set_ = VK_NULL_HANDLE;
    VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    ai.descriptorPool = pool_;
    ai.descriptorSetCount = 1;
    ai.pSetLayouts = &pipelines_.visibilityLayout;
    VK_CHECK(vkAllocateDescriptorSets(device_->handle(), &ai, &set_));

    VkDescriptorImageInfo idsInfo{sampler_, ids_->view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkDescriptorImageInfo outInfo{VK_NULL_HANDLE, resolved.view, VK_IMAGE_LAYOUT_GENERAL};
    std::array<VkDescriptorBufferInfo, 4> buffers = {
        VkDescriptorBufferInfo{drawUniforms.handle(), 0, VK_WHOLE_SIZE},
        VkDescriptorBufferInfo{indices.handle(), 0, VK_WHOLE_SIZE},
        VkDescriptorBufferInfo{positions.handle(), 0, VK_WHOLE_SIZE},
        VkDescriptorBufferInfo{attributes.handle(), 0, VK_WHOLE_SIZE}};
    std::array<VkWriteDescriptorSet, 6> writes{};
    for (auto& w : writes) {
        w.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
        w.dstSet = set_;
        w.descriptorCount = 1;
    }
    writes[0].dstBinding = VIS_BINDING_IDS;
    writes[0].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    writes[0].pImageInfo = &idsInfo;
    const std::uint32_t bufferBindings[4] = {VIS_BINDING_DRAWS, VIS_BINDING_INDICES, VIS_BINDING_POSITIONS,
                                             VIS_BINDING_ATTRIBUTES};
    for (int k = 0; k < 4; ++k) {
        writes[1 + k].dstBinding = bufferBindings[k];
        writes[1 + k].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        writes[1 + k].pBufferInfo = &buffers[k];
    }
    writes[5].dstBinding = VIS_BINDING_OUTPUT;
    writes[5].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    writes[5].pImageInfo = &outInfo;
    vkUpdateDescriptorSets(device_->handle(), static_cast<std::uint32_t>(writes.size()), writes.data(), 0, nullptr);
}

void VisibilityPass::recordShading(VkCommandBuffer cmd, VkDescriptorSet frameSet, VkDescriptorSet lightsSet,
                                   const std::vector<VkDescriptorSet>& materialSets,
                                   const std::vector<MaterialRegion>& regions, std::uint32_t drawCount,
                                   VkDeviceSize drawStride) {
    VkPipelineLayout layout = pipelines_.visibilityShadeLayout;
    VkDescriptorSet sets[3] = {frameSet, set_, lightsSet};
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 3, sets, 0, nullptr);
    auto dispatch = [&](int material, int features, const PixelRect& r, bool first) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelines_.visibilityShade(features));
        const int m = material < 0 ? int(materialSets.size()) - 1 : material;  // any set has the env
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 3, 1, &materialSets[m], 0, nullptr);
        gpu_layout::VisShadePush push{
            glm::ivec4(material, int(drawCount), int(samples_), int(drawStride / sizeof(glm::vec4))),
            glm::ivec4(r.x, r.y, r.width, r.height), glm::ivec4(first ? 1 : 0, 0, 0, 0)};
        vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
        vkCmdDispatch(cmd, (std::uint32_t(r.width) + 7) / 8, (std::uint32_t(r.height) + 7) / 8, 1);
        gpu::computeToComputeBarrier(cmd);  // the next dispatch adds to what this one wrote
    };
    // The first material's dispatch covers the whole target (background included), one pass
    // over the ids for the common single-material scene.
    const PixelRect all{0, 0, std::int32_t(width_), std::int32_t(height_)};
    std::size_t next = 0;
    while (next < regions.size() && regions[next].rect.empty()) ++next;
    if (next < regions.size())
        dispatch(regions[next].material, regions[next].features, all, true);
    else
        dispatch(-1, 0, all, true);
    for (std::size_t k = next + 1; k < regions.size(); ++k)
        if (!regions[k].rect.empty()) dispatch(regions[k].material, regions[k].features, regions[k].rect, false);
}

}  // namespace heliograph::render
