// What the renderer keeps for one device across scenes and frames: the pipelines (built on first
// use), the fixed samplers, the display pass (tone mapping and sRGB encoding on the GPU, so
// frames come back as RGBA8 with no per-pixel CPU work; tonemap.cpp's displayEncode is the
// reference it is tested on), the decoded material textures, a 1-texel black cube for "no
// environment", the frame timer, and the visibility shading's descriptor set.
#pragma once

#include <cstdint>
#include <memory>

#include "pipeline/gpu/buffer.h"
#include "pipeline/gpu/compute.h"
#include "pipeline/gpu/device.h"
#include "pipeline/gpu/gpu_timer.h"
#include "pipeline/gpu/texture_pool.h"
#include "stages/render/gpu_scene.h"
#include "stages/render/pipelines.h"

namespace heliograph::render {

struct RenderDevice {
    std::shared_ptr<const gpu::Device> device;
    std::shared_ptr<gpu::TexturePool> pool;
    std::unique_ptr<RenderPipelines> pipelines;
    std::unique_ptr<TextureCache> textures;
    std::unique_ptr<gpu::GpuTimer> timer;
    VkSampler shadowSampler = VK_NULL_HANDLE;  // depth comparison: bilinear fraction of lit texels
    VkSampler iblSampler = VK_NULL_HANDLE;     // trilinear, clamped: the environment's cubes
    VkSampler lutSampler = VK_NULL_HANDLE;     // bilinear, one mip: the BRDF LUT
    std::unique_ptr<gpu::ComputePipeline> display;
    std::unique_ptr<gpu::Buffer> srgbTable;  // srgbMidpoints() for the display pass
    std::shared_ptr<const gpu::Texture> blackCube;
    // The visibility shading's set (ids, draws, geometry, output), rewritten before each frame
    // that shades through it, so nothing needs to remember what it points at.
    VkDescriptorPool visibilityPool = VK_NULL_HANDLE;
    VkDescriptorSet visibilitySet = VK_NULL_HANDLE;
    VkSampler idsSampler = VK_NULL_HANDLE;

    RenderDevice() = default;
    ~RenderDevice();
    RenderDevice(const RenderDevice&) = delete;
    RenderDevice& operator=(const RenderDevice&) = delete;
};

std::unique_ptr<RenderDevice> createRenderDevice(std::shared_ptr<const gpu::Device> device,
                                                 std::shared_ptr<gpu::TexturePool> pool);

// The sample count used for `requested` (1, 2, 4, 8) on this device: the largest not above it
// that colour and depth attachments both support.
std::uint32_t supportedSamples(const gpu::Device& device, std::uint32_t requested);
VkSampleCountFlagBits sampleBits(std::uint32_t samples);

}  // namespace heliograph::render
