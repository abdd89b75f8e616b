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

std::string visibilityUnsupportedReason(const gpu::Device& device, VkSampleCountFlagBits samples) {
    if (!device.enabledFeatures().geometryShader) return "the device has no gl_PrimitiveID in fragment shaders";
    VkImageFormatProperties p{};
    const VkImageUsageFlags usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
    if (vkGetPhysicalDeviceImageFormatProperties(device.physical(), kVisibilityFormat, VK_IMAGE_TYPE_2D,
                                                 VK_IMAGE_TILING_OPTIMAL, usage, 0, &p) != VK_SUCCESS ||
        !(p.sampleCounts & samples) || !(device.properties().limits.sampledImageColorSampleCounts & samples))
        return "the device cannot sample R32_SFLOAT attachments at this sample count";
    return {};
}

void writeVisibilitySet(const gpu::Device& device, VkDescriptorSet set, VkSampler idsSampler,
                        const VisibilityInputs& in) {
    const VkDescriptorImageInfo ids{idsSampler, in.ids.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    const VkDescriptorImageInfo output{VK_NULL_HANDLE, in.resolved.view, VK_IMAGE_LAYOUT_GENERAL};
    const std::array<VkDescriptorBufferInfo, 4> buffers = {
        VkDescriptorBufferInfo{in.drawUniforms.handle(), 0, VK_WHOLE_SIZE},
        VkDescriptorBufferInfo{in.geometry.indices->handle(), 0, VK_WHOLE_SIZE},
        VkDescriptorBufferInfo{in.geometry.positions->handle(), 0, VK_WHOLE_SIZE},
        VkDescriptorBufferInfo{in.geometry.attributes->handle(), 0, VK_WHOLE_SIZE}};
    const std::uint32_t bufferBindings[4] = {VIS_BINDING_DRAWS, VIS_BINDING_INDICES, VIS_BINDING_POSITIONS,
                                             VIS_BINDING_ATTRIBUTES};
    auto write = [&](std::uint32_t binding, VkDescriptorType type) {
        return VkWriteDescriptorSet{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                                    .dstSet = set,
                                    .dstBinding = binding,
                                    .descriptorCount = 1,
                                    .descriptorType = type};
    };
    std::array<VkWriteDescriptorSet, 6> writes{};
    writes[0] = write(VIS_BINDING_IDS, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER);
    writes[0].pImageInfo = &ids;
    for (int k = 0; k < 4; ++k) {
        writes[1 + k] = write(bufferBindings[k], VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
        writes[1 + k].pBufferInfo = &buffers[k];
    }
    writes[5] = write(VIS_BINDING_OUTPUT, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE);
    writes[5].pImageInfo = &output;
    vkUpdateDescriptorSets(device.handle(), std::uint32_t(writes.size()), writes.data(), 0, nullptr);
}

void recordVisibilityShading(VkCommandBuffer cmd, RenderPipelines& pipelines, const VisibilityShading& v,
                             const std::vector<MaterialRegion>& regions) {
    const VkPipelineLayout layout = pipelines.visibilityShadeLayout;
    const VkDescriptorSet sets[3] = {v.frameSet, v.visibilitySet, v.lightsSet};
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 3, sets, 0, nullptr);
    auto dispatch = [&](int material, int features, const PixelRect& r, bool first) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelines.visibilityShade(features));
        const int m = material < 0 ? int(v.materialSets.size()) - 1 : material;  // any set has the env
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 3, 1, &v.materialSets[m], 0, nullptr);
        const gpu_layout::VisShadePush push{
            .pass = glm::ivec4(material, int(v.drawCount), int(v.samples), int(v.drawStride / sizeof(glm::vec4))),
            .rect = glm::ivec4(r.x, r.y, r.width, r.height),
            .flags = glm::ivec4(first ? 1 : 0, 0, 0, 0)};
        vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
        vkCmdDispatch(cmd, (std::uint32_t(r.width) + 7) / 8, (std::uint32_t(r.height) + 7) / 8, 1);
        gpu::computeToComputeBarrier(cmd);  // the next dispatch adds to what this one wrote
    };
    // The first material's dispatch covers the whole target (background included), one pass
    // over the ids for the common single-material scene.
    const PixelRect all{0, 0, std::int32_t(v.width), std::int32_t(v.height)};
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
