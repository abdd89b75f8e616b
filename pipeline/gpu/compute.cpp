#include "pipeline/gpu/compute.h"

#include "pipeline/gpu/buffer.h"
#include "pipeline/gpu/texture_pool.h"
#include "pipeline/gpu/vk_check.h"
#include "shaders/registry.h"

#include <algorithm>
#include <map>

namespace heliograph::gpu {

ComputePipeline::ComputePipeline(std::shared_ptr<const Device> device, const std::string& shaderName,
                                 std::vector<VkDescriptorType> bindings, std::uint32_t pushConstantBytes)
    : device_(std::move(device)), name_(shaderName), bindings_(std::move(bindings)) {
    VkDevice dev = device_->handle();
    auto code = shaders::spirv(shaderName);
    VkShaderModuleCreateInfo mi{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    mi.codeSize = code.size_bytes();
    mi.pCode = code.data();
    VK_CHECK(vkCreateShaderModule(dev, &mi, nullptr, &module_));

    std::vector<VkDescriptorSetLayoutBinding> lb;
    for (std::uint32_t i = 0; i < bindings_.size(); ++i)
        lb.push_back({i, bindings_[i], 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
    VkDescriptorSetLayoutCreateInfo li{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    li.bindingCount = static_cast<std::uint32_t>(lb.size());
    li.pBindings = lb.data();
    VK_CHECK(vkCreateDescriptorSetLayout(dev, &li, nullptr, &setLayout_));

    VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, pushConstantBytes};
    VkPipelineLayoutCreateInfo pli{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    pli.setLayoutCount = 1;
    pli.pSetLayouts = &setLayout_;
    pli.pushConstantRangeCount = pushConstantBytes ? 1 : 0;
    pli.pPushConstantRanges = &range;
    VK_CHECK(vkCreatePipelineLayout(dev, &pli, nullptr, &layout_));

    VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    ci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    ci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    ci.stage.module = module_;
    ci.stage.pName = "main";
    ci.layout = layout_;
    VK_CHECK(vkCreateComputePipelines(dev, VK_NULL_HANDLE, 1, &ci, nullptr, &pipeline_));

    // Enough sets for the largest bake (one per face-mip dispatch); sets are freed with the pool.
    constexpr std::uint32_t kMaxSets = 64;
    std::map<VkDescriptorType, std::uint32_t> counts;
    for (auto t : bindings_) counts[t] += kMaxSets;
    std::vector<VkDescriptorPoolSize> sizes;
    for (auto [t, n] : counts) sizes.push_back({t, n});
    VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    dpi.maxSets = kMaxSets;
    dpi.poolSizeCount = static_cast<std::uint32_t>(sizes.size());
    dpi.pPoolSizes = sizes.data();
    VK_CHECK(vkCreateDescriptorPool(dev, &dpi, nullptr, &pool_));
}

ComputePipeline::~ComputePipeline() {
    VkDevice dev = device_->handle();
    vkDestroyDescriptorPool(dev, pool_, nullptr);
    vkDestroyPipeline(dev, pipeline_, nullptr);
    vkDestroyPipelineLayout(dev, layout_, nullptr);
    vkDestroyDescriptorSetLayout(dev, setLayout_, nullptr);
    vkDestroyShaderModule(dev, module_, nullptr);
}

VkDescriptorSet ComputePipeline::makeSet(const std::vector<DescriptorWrite>& writes) {
    VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    ai.descriptorPool = pool_;
    ai.descriptorSetCount = 1;
    ai.pSetLayouts = &setLayout_;
    VkDescriptorSet set = VK_NULL_HANDLE;
    VK_CHECK(vkAllocateDescriptorSets(device_->handle(), &ai, &set));
    std::vector<VkDescriptorImageInfo> images(writes.size());
    std::vector<VkDescriptorBufferInfo> buffers(writes.size());
    std::vector<VkWriteDescriptorSet> w(writes.size());
    for (std::uint32_t i = 0; i < writes.size(); ++i) {
        w[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w[i].dstSet = set;
        w[i].dstBinding = i;
        w[i].descriptorCount = 1;
        w[i].descriptorType = writes[i].type;
        if (writes[i].type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER || writes[i].type == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER) {
            buffers[i] = {writes[i].buffer, 0, writes[i].range};
            w[i].pBufferInfo = &buffers[i];
        } else {
            images[i] = {writes[i].sampler, writes[i].view, writes[i].layout};
            w[i].pImageInfo = &images[i];
        }
    }
    vkUpdateDescriptorSets(device_->handle(), static_cast<std::uint32_t>(w.size()), w.data(), 0, nullptr);
    return set;
}

void ComputePipeline::resetSets() { VK_CHECK(vkResetDescriptorPool(device_->handle(), pool_, 0)); }

void ComputePipeline::bind(VkCommandBuffer cmd, VkDescriptorSet set, const void* push, std::uint32_t pushBytes) const {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &set, 0, nullptr);
    if (pushBytes) vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, pushBytes, push);
}

void ComputePipeline::dispatch2D(VkCommandBuffer cmd, std::uint32_t width, std::uint32_t height,
                                 std::uint32_t layers) const {
    vkCmdDispatch(cmd, (width + 7) / 8, (height + 7) / 8, layers);
}

VkSampler createSampler(const Device& device, VkFilter filter, VkSamplerMipmapMode mipmap, VkSamplerAddressMode u,
                        VkSamplerAddressMode v, float maxLod) {
    VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    si.magFilter = filter;
    si.minFilter = filter;
    si.mipmapMode = mipmap;
    si.addressModeU = u;
    si.addressModeV = v;
    si.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    si.maxLod = maxLod;
    VkSampler s = VK_NULL_HANDLE;
    VK_CHECK(vkCreateSampler(device.handle(), &si, nullptr, &s));
    return s;
}

void destroySampler(const Device& device, VkSampler sampler) { vkDestroySampler(device.handle(), sampler, nullptr); }

void imageBarrier(VkCommandBuffer cmd, const Texture& t, VkImageLayout from, VkImageLayout to, int mip) {
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    b.srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT;
    b.dstStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    b.dstAccessMask = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = t.image();
    std::uint32_t base = mip < 0 ? 0u : static_cast<std::uint32_t>(mip);
    std::uint32_t count = mip < 0 ? t.desc().mipCount : 1u;
    b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, base, count, 0, t.desc().layers()};
    VkDependencyInfo di{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    di.imageMemoryBarrierCount = 1;
    di.pImageMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cmd, &di);
}

void computeToComputeBarrier(VkCommandBuffer cmd) {
    VkMemoryBarrier2 m{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    m.srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    m.srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT;
    m.dstStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    m.dstAccessMask = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
    VkDependencyInfo di{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    di.memoryBarrierCount = 1;
    di.pMemoryBarriers = &m;
    vkCmdPipelineBarrier2(cmd, &di);
}

namespace {
VkBufferImageCopy regionOf(const Texture& t, std::uint32_t mip, VkDeviceSize offset) {
    VkBufferImageCopy r{};
    r.bufferOffset = offset;
    r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, mip, 0, t.desc().layers()};
    r.imageExtent = {std::max(1u, t.desc().width >> mip), std::max(1u, t.desc().height >> mip), 1};
    return r;
}
}  // namespace

void copyBufferToTexture(VkCommandBuffer cmd, const Buffer& src, VkDeviceSize offset, const Texture& dst,
                         std::uint32_t mip) {
    auto r = regionOf(dst, mip, offset);
    vkCmdCopyBufferToImage(cmd, src.handle(), dst.image(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &r);
}

void copyTextureToBuffer(VkCommandBuffer cmd, const Texture& src, std::uint32_t mip, const Buffer& dst,
                         VkDeviceSize offset) {
    auto r = regionOf(src, mip, offset);
    vkCmdCopyImageToBuffer(cmd, src.image(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, dst.handle(), 1, &r);
}

}  // namespace heliograph::gpu
