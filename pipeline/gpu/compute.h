// Compute pipelines built from embedded SPIR-V, their descriptor sets, and the image barriers
// and copies the bake records between dispatches.
#pragma once

#include "pipeline/gpu/device.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace heliograph::gpu {

class Buffer;
class Texture;

// One descriptor to bind: an image (sampled or storage) or a buffer.
struct DescriptorWrite {
    VkDescriptorType type;
    VkImageView view = VK_NULL_HANDLE;
    VkSampler sampler = VK_NULL_HANDLE;
    VkImageLayout layout = VK_IMAGE_LAYOUT_GENERAL;
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceSize range = VK_WHOLE_SIZE;

    static DescriptorWrite sampled(VkImageView v, VkSampler s,
                                   VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL) {
        return {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, v, s, layout};
    }
    static DescriptorWrite storageImage(VkImageView v) {
        return {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, v, VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL};
    }
    static DescriptorWrite storageBuffer(VkBuffer b) {
        DescriptorWrite w{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
        w.buffer = b;
        return w;
    }
};

class ComputePipeline {
public:
    // `bindings` lists the descriptor types of set 0, binding 0..n-1.
    ComputePipeline(std::shared_ptr<const Device> device, const std::string& shaderName,
                    std::vector<VkDescriptorType> bindings, std::uint32_t pushConstantBytes);
    ~ComputePipeline();
    ComputePipeline(const ComputePipeline&) = delete;
    ComputePipeline& operator=(const ComputePipeline&) = delete;

    // Allocates a descriptor set from this pipeline's own pool (freed with the pipeline).
    VkDescriptorSet makeSet(const std::vector<DescriptorWrite>& writes);
    // Returns every set made so far to the pool (call when their command buffers have completed).
    void resetSets();
    void bind(VkCommandBuffer cmd, VkDescriptorSet set, const void* push, std::uint32_t pushBytes) const;
    // Dispatches enough 8x8 groups to cover width x height, `layers` deep.
    void dispatch2D(VkCommandBuffer cmd, std::uint32_t width, std::uint32_t height, std::uint32_t layers) const;

    const std::string& name() const { return name_; }

private:
    std::shared_ptr<const Device> device_;
    std::string name_;
    std::vector<VkDescriptorType> bindings_;
    VkShaderModule module_ = VK_NULL_HANDLE;
    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
    VkDescriptorPool pool_ = VK_NULL_HANDLE;
};

// Samplers the passes use (owned by the caller, destroyed with destroySampler).
VkSampler createSampler(const Device& device, VkFilter filter, VkSamplerMipmapMode mipmap,
                        VkSamplerAddressMode u, VkSamplerAddressMode v, float maxLod);
void destroySampler(const Device& device, VkSampler sampler);

// Transition every subresource of `texture` (or one mip when mip >= 0) between layouts, with a
// full memory dependency: the bake is a chain of passes that each read what the last wrote.
void imageBarrier(VkCommandBuffer cmd, const Texture& texture, VkImageLayout from, VkImageLayout to, int mip = -1);
void computeToComputeBarrier(VkCommandBuffer cmd);

// Copies between a texture mip (all layers) and a host-visible buffer, tightly packed, layer-major.
void copyBufferToTexture(VkCommandBuffer cmd, const Buffer& src, VkDeviceSize offset, const Texture& dst,
                         std::uint32_t mip);
void copyTextureToBuffer(VkCommandBuffer cmd, const Texture& src, std::uint32_t mip, const Buffer& dst,
                         VkDeviceSize offset);

}  // namespace heliograph::gpu
