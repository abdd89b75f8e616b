// What the files of the Baker share and nothing else includes: its pipelines and samplers, the
// bright-texel split every convolution reads, and small helpers. One file per concern:
// baker.cpp (the bake's order, mips, transfers), baker_bright.cpp (the bright-texel split),
// baker_irradiance.cpp (the three irradiance methods), baker_prefilter.cpp (the prefiltered
// mips: exact sums and sampled, coarse evaluation), baker_lut_sky.cpp (BRDF LUT and SkyLight).
#pragma once

#include "pipeline/gpu/buffer.h"
#include "pipeline/gpu/gpu_timer.h"
#include "shaders/common/bake_interface.h"
#include "stages/bake/baker.h"
#include "stages/bake/light_extraction.h"

#include <algorithm>
#include <memory>
#include <span>
#include <vector>

namespace heliograph::bake {

inline constexpr VkFormat kWorkFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
inline constexpr VkImageUsageFlags kCubeUsage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                                VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
inline constexpr VkImageLayout kGeneral = VK_IMAGE_LAYOUT_GENERAL;
inline constexpr VkImageLayout kReadOnly = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;

template <typename T>
std::unique_ptr<gpu::Buffer> tableBuffer(const std::shared_ptr<const gpu::Device>& device, const std::vector<T>& data) {
    auto b = std::make_unique<gpu::Buffer>(device, std::max<VkDeviceSize>(16, data.size() * sizeof(T)),
                                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    if (!data.empty()) b->write(std::span<const T>(data));
    return b;
}

struct Baker::Pipelines {
    gpu::ComputePipeline equirect, downsample, splitBright, brightMoments, convolve, interpolatePrefilter, convolveExact, brdf, sky;
    VkSampler equirectSampler, cubeSampler, nearestSampler;
    gpu::GpuTimer timer;
    const gpu::Device& device;

    explicit Pipelines(const std::shared_ptr<const gpu::Device>& d)
        : equirect(d, "bake/equirect_to_cube.comp",
                   {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                   sizeof(EquirectToCubePush)),
          downsample(d, "bake/downsample_cube.comp",
                     {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                     sizeof(DownsamplePush)),
          splitBright(d, "bake/split_bright.comp",
                      {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                       VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                       VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                      sizeof(SplitBrightPush)),
          brightMoments(d, "bake/bright_moments.comp",
                        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                         VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                        sizeof(BrightMomentsPush)),
          convolve(d, "bake/convolve.comp",
                   {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                    VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                    VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                   sizeof(ConvolvePush)),
          interpolatePrefilter(d, "bake/interpolate_prefilter.comp",
                               {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                                VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                               sizeof(InterpolatePrefilterPush)),
          convolveExact(
              d, "bake/convolve_exact.comp",
              {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
               VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
               VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
              sizeof(ConvolveExactPush)),
          brdf(d, "bake/brdf_lut.comp", {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
               sizeof(BrdfLutPush)),
          sky(d, "bake/sky.comp", {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}, sizeof(SkyPush)),
          equirectSampler(gpu::createSampler(*d, VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                             VK_SAMPLER_ADDRESS_MODE_REPEAT, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                             0.0f)),
          // Bilinear within the nearest mip rather than trilinear: on lavapipe 1.4x faster for the
          // sampled prefilter at the same measured error (mip 1 of the studio HDR 0.70% / 6.2% mean
          // / max against 0.70% / 5.6%), since FIS already matches each sample's footprint.
          cubeSampler(gpu::createSampler(*d, VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                         VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                         VK_LOD_CLAMP_NONE)),
          nearestSampler(gpu::createSampler(*d, VK_FILTER_NEAREST, VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                            VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                            VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, 0.0f)),
          timer(d, 4),
          device(*d) {}

    ~Pipelines() {
        gpu::destroySampler(device, equirectSampler);
        gpu::destroySampler(device, cubeSampler);
        gpu::destroySampler(device, nearestSampler);
    }
};


// The environment with its bright texels taken out (or the environment itself when none were),
// and the bright texels' table on the device: what the irradiance and prefilter passes read.
struct Baker::Residual {
    std::shared_ptr<const gpu::Texture> env;
    BrightTexels bright;
    std::unique_ptr<gpu::Buffer> lights;  // bright_moments.comp's table
    std::unique_ptr<gpu::Buffer> cells;   // ... and each bright texel's 64 cells
    std::unique_ptr<gpu::Buffer> cones;   // per run of 64 lights: (axis, half-angle)
};

}  // namespace heliograph::bake
