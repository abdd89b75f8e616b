#include "stages/render/render_device.h"

#include <algorithm>
#include <array>
#include <cstring>

#include "pipeline/gpu/vk_check.h"
#include "shaders/render/render_interface.h"
#include "stages/render/tonemap.h"

namespace heliograph::render {

namespace {

void createSamplers(RenderDevice& r) {
    VkDevice d = r.device->handle();
    VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    si.magFilter = si.minFilter = VK_FILTER_LINEAR;
    si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
    si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    si.maxLod = VK_LOD_CLAMP_NONE;
    VK_CHECK(vkCreateSampler(d, &si, nullptr, &r.iblSampler));
    si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    si.maxLod = 0.0f;
    VK_CHECK(vkCreateSampler(d, &si, nullptr, &r.lutSampler));
    // Comparison sampler: each tap returns the bilinear-filtered fraction of lit texels.
    si.compareEnable = VK_TRUE;
    si.compareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
    si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
    si.borderColor = VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE;
    VkFormatProperties fp;
    vkGetPhysicalDeviceFormatProperties(r.device->physical(), kDepthFormat, &fp);
    if (!(fp.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT))
        si.magFilter = si.minFilter = VK_FILTER_NEAREST;
    VK_CHECK(vkCreateSampler(d, &si, nullptr, &r.shadowSampler));
    r.idsSampler =
        gpu::createSampler(*r.device, VK_FILTER_NEAREST, VK_SAMPLER_MIPMAP_MODE_NEAREST,
                           VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, 0.0f);
}

void createDisplayPass(RenderDevice& r) {
    r.display = std::make_unique<gpu::ComputePipeline>(
        r.device, "render/display_encode.comp",
        std::vector<VkDescriptorType>{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                      VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER},
        sizeof(gpu_layout::DisplayPush));
    // A std140 array of 64 vec4s, the first 255 floats the midpoints (display_encode.comp).
    r.srgbTable = std::make_unique<gpu::Buffer>(r.device, 64 * sizeof(glm::vec4), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
    std::memset(r.srgbTable->mapped(), 0, 64 * sizeof(glm::vec4));
    std::memcpy(r.srgbTable->mapped(), srgbMidpoints().data(), sizeof(float) * srgbMidpoints().size());
}

// The cube every environment slot reads when there is no environment.
void createBlackCube(RenderDevice& r) {
    r.blackCube = r.pool->allocCubemap(1, VK_FORMAT_R32G32B32A32_SFLOAT, 1,
                                       VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT);
    r.device->submitAndWait([&](VkCommandBuffer cmd) {
        gpu::imageBarrier(cmd, *r.blackCube, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
        VkClearColorValue zero{};
        VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 6};
        vkCmdClearColorImage(cmd, r.blackCube->image(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &zero, 1, &range);
        gpu::imageBarrier(cmd, *r.blackCube, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                          VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    });
}

void createVisibilitySet(RenderDevice& r) {
    const std::array<VkDescriptorPoolSize, 3> sizes = {
        VkDescriptorPoolSize{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1},
        VkDescriptorPoolSize{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 4},
        VkDescriptorPoolSize{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1}};
    const VkDescriptorPoolCreateInfo pi{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                        .maxSets = 1,
                                        .poolSizeCount = std::uint32_t(sizes.size()),
                                        .pPoolSizes = sizes.data()};
    VK_CHECK(vkCreateDescriptorPool(r.device->handle(), &pi, nullptr, &r.visibilityPool));
    const VkDescriptorSetAllocateInfo ai{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
                                         .descriptorPool = r.visibilityPool,
                                         .descriptorSetCount = 1,
                                         .pSetLayouts = &r.pipelines->visibilityLayout};
    VK_CHECK(vkAllocateDescriptorSets(r.device->handle(), &ai, &r.visibilitySet));
}

}  // namespace

std::unique_ptr<RenderDevice> createRenderDevice(std::shared_ptr<const gpu::Device> device,
                                                 std::shared_ptr<gpu::TexturePool> pool) {
    auto r = std::make_unique<RenderDevice>();
    r->device = std::move(device);
    r->pool = std::move(pool);
    r->pipelines = std::make_unique<RenderPipelines>(r->device);
    r->textures = std::make_unique<TextureCache>(r->device, r->pool);
    r->timer = std::make_unique<gpu::GpuTimer>(r->device, 4);
    createSamplers(*r);
    createDisplayPass(*r);
    createBlackCube(*r);
    createVisibilitySet(*r);
    return r;
}

RenderDevice::~RenderDevice() {
    if (!device) return;
    VkDevice d = device->handle();
    if (visibilityPool) vkDestroyDescriptorPool(d, visibilityPool, nullptr);
    for (VkSampler s : {shadowSampler, iblSampler, lutSampler, idsSampler})
        if (s) vkDestroySampler(d, s, nullptr);
}

VkSampleCountFlagBits sampleBits(std::uint32_t n) {
    return n >= 8   ? VK_SAMPLE_COUNT_8_BIT
           : n >= 4 ? VK_SAMPLE_COUNT_4_BIT
           : n >= 2 ? VK_SAMPLE_COUNT_2_BIT
                    : VK_SAMPLE_COUNT_1_BIT;
}

std::uint32_t supportedSamples(const gpu::Device& device, std::uint32_t requested) {
    VkImageFormatProperties cp{}, dp{};
    VK_CHECK(vkGetPhysicalDeviceImageFormatProperties(device.physical(), kColorFormat, VK_IMAGE_TYPE_2D,
                                                      VK_IMAGE_TILING_OPTIMAL, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, 0,
                                                      &cp));
    VK_CHECK(vkGetPhysicalDeviceImageFormatProperties(device.physical(), kDepthFormat, VK_IMAGE_TYPE_2D,
                                                      VK_IMAGE_TILING_OPTIMAL,
                                                      VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, 0, &dp));
    const VkPhysicalDeviceLimits& limits = device.properties().limits;
    const VkSampleCountFlags ok =
        cp.sampleCounts & dp.sampleCounts & limits.framebufferColorSampleCounts & limits.framebufferDepthSampleCounts;
    for (std::uint32_t n = std::max(1u, requested); n > 1; n /= 2)
        if (ok & sampleBits(n)) return n;
    return 1;
}

}  // namespace heliograph::render
