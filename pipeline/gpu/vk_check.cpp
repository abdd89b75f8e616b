#include "pipeline/gpu/vk_check.h"

#include <filesystem>

namespace heliograph::gpu {

GpuError::GpuError(const std::string& what, VkResult result) : std::runtime_error(what), result_(result) {}

const char* resultName(VkResult r) {
    switch (r) {
#define HG_CASE(x) \
    case x:        \
        return #x;
        HG_CASE(VK_SUCCESS)
        HG_CASE(VK_NOT_READY)
        HG_CASE(VK_TIMEOUT)
        HG_CASE(VK_INCOMPLETE)
        HG_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
        HG_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        HG_CASE(VK_ERROR_INITIALIZATION_FAILED)
        HG_CASE(VK_ERROR_DEVICE_LOST)
        HG_CASE(VK_ERROR_MEMORY_MAP_FAILED)
        HG_CASE(VK_ERROR_LAYER_NOT_PRESENT)
        HG_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
        HG_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
        HG_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
        HG_CASE(VK_ERROR_TOO_MANY_OBJECTS)
        HG_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
        HG_CASE(VK_ERROR_FRAGMENTED_POOL)
        HG_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
#undef HG_CASE
        default:
            return "VK_ERROR_(unknown)";
    }
}

void checkVk(VkResult r, const char* call, const char* file, int line) {
    if (r == VK_SUCCESS) return;
    throw GpuError(std::string(call) + " failed with " + resultName(r) + " (" +
                       std::filesystem::path(file).filename().string() + ":" + std::to_string(line) + ")",
                   r);
}

}  // namespace heliograph::gpu
