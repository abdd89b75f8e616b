// heliograph doctor: what Vulkan sees and the limits and formats the bake and renderer rely on.
#include "pipeline/cli/commands.h"
#include "pipeline/gpu/device.h"
#include "pipeline/gpu/texture_pool.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

namespace heliograph::cli {
namespace {

struct FormatUse {
    VkFormat format;
    const char* name;
    const char* usedFor;
};
constexpr FormatUse kFormats[] = {
    {VK_FORMAT_R32G32B32A32_SFLOAT, "R32G32B32A32_SFLOAT", "bake working cubes, lat-long sources"},
    {VK_FORMAT_R16G16B16A16_SFLOAT, "R16G16B16A16_SFLOAT", "render targets"},
    {VK_FORMAT_R16G16_SFLOAT, "R16G16_SFLOAT", "BRDF LUT"},
    {VK_FORMAT_R8G8B8A8_SRGB, "R8G8B8A8_SRGB", "material textures"},
    {VK_FORMAT_R8G8B8A8_UNORM, "R8G8B8A8_UNORM", "material textures, 8-bit output"},
    {VK_FORMAT_D32_SFLOAT, "D32_SFLOAT", "depth, shadow map"},
};

std::string features(VkFormatFeatureFlags f) {
    std::string s;
    auto add = [&](VkFormatFeatureFlags bit, const char* n) {
        if (f & bit) s += (s.empty() ? "" : " ") + std::string(n);
    };
    add(VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT, "sampled");
    add(VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT, "filter");
    add(VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT, "storage");
    add(VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT, "color");
    add(VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT, "blend");
    add(VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT, "depth");
    return s.empty() ? "none" : s;
}

}  // namespace

Command registerDoctor(CLI::App& app) {
    auto* cmd = app.add_subcommand("doctor", "print the Vulkan devices, the chosen one's driver, limits and formats");
    auto gpu = std::make_shared<GpuOptions>();
    auto json = std::make_shared<bool>(false);
    addGpuOptions(*cmd, *gpu);
    cmd->add_flag("--json", *json, "print one JSON document");
    return [gpu, json]() {
        auto all = gpu::listPhysicalDevices();
        auto device = gpu::Device::create({gpu->device, gpu->validation});
        const auto& p = device->properties();
        const auto& l = p.limits;
        nlohmann::json j;
        for (const auto& d : all) j["devices"].push_back({{"index", d.index}, {"name", d.name}, {"type", d.type}});
        j["chosen"] = {{"index", device->info().index},
                       {"name", device->info().name},
                       {"type", device->info().type},
                       {"driver", device->info().driverName},
                       {"driver_info", device->info().driverInfo},
                       {"api_version", fmt::format("{}.{}.{}", VK_API_VERSION_MAJOR(p.apiVersion),
                                                   VK_API_VERSION_MINOR(p.apiVersion), VK_API_VERSION_PATCH(p.apiVersion))},
                       {"validation_layers", device->validationEnabled()}};
        j["limits"] = {{"maxBoundDescriptorSets", l.maxBoundDescriptorSets},
                       {"maxPerStageDescriptorSamplers", l.maxPerStageDescriptorSamplers},
                       {"maxPerStageDescriptorSampledImages", l.maxPerStageDescriptorSampledImages},
                       {"maxPerStageDescriptorStorageImages", l.maxPerStageDescriptorStorageImages},
                       {"maxImageDimension2D", l.maxImageDimension2D},
                       {"maxImageDimensionCube", l.maxImageDimensionCube},
                       {"maxComputeWorkGroupInvocations", l.maxComputeWorkGroupInvocations},
                       {"maxComputeSharedMemorySize", l.maxComputeSharedMemorySize},
                       {"maxPushConstantsSize", l.maxPushConstantsSize},
                       {"maxStorageBufferRange", l.maxStorageBufferRange},
                       {"timestampPeriodNs", l.timestampPeriod},
                       {"deviceLocalHeapBytes", device->deviceLocalHeapBytes()}};
        for (const auto& f : kFormats) {
            VkFormatProperties fp;
            vkGetPhysicalDeviceFormatProperties(device->physical(), f.format, &fp);
            j["formats"][f.name] = {{"optimal", features(fp.optimalTilingFeatures)}, {"used_for", f.usedFor}};
        }
        if (*json) {
            std::cout << j.dump(2) << "\n";
            return 0;
        }
        std::cout << "Vulkan devices:\n";
        for (const auto& d : all)
            std::cout << fmt::format("  {} {} ({}){}\n", d.index, d.name, d.type,
                                     d.index == device->info().index ? "  <- chosen" : "");
        const auto& c = j["chosen"];
        std::cout << fmt::format("device:   {}\ndriver:   {} {}\nVulkan:   {}\nvalidation layers: {}\n",
                                 c["name"].get<std::string>(), c["driver"].get<std::string>(),
                                 c["driver_info"].get<std::string>(), c["api_version"].get<std::string>(),
                                 device->validationEnabled() ? "on" : "off (--validation or HELIOGRAPH_VALIDATION=1)");
        std::cout << "limits:\n";
        for (auto& [k, v] : j["limits"].items()) std::cout << fmt::format("  {:<36} {}\n", k, v.dump());
        // What the bake and the renderer may allocate (TexturePool's budget), not the whole heap.
        std::cout << fmt::format("  texture budget                       {:.0f} MiB (of a {:.0f} MiB heap)\n",
                                 gpu::TexturePool(device).budget() / 1048576.0,
                                 device->deviceLocalHeapBytes() / 1048576.0);
        std::cout << "formats (optimal tiling):\n";
        for (auto& [k, v] : j["formats"].items())
            std::cout << fmt::format("  {:<22} {:<40} {}\n", k, v["optimal"].get<std::string>(),
                                     v["used_for"].get<std::string>());
        return 0;
    };
}

}  // namespace heliograph::cli
