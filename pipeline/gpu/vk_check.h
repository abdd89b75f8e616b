// Every Vulkan call's result is checked: a failure throws GpuError naming the call and the result.
#pragma once

#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>

namespace heliograph::gpu {

class GpuError : public std::runtime_error {
public:
    GpuError(const std::string& what, VkResult result);
    VkResult result() const { return result_; }

private:
    VkResult result_;
};

const char* resultName(VkResult r);
void checkVk(VkResult r, const char* call, const char* file, int line);

}  // namespace heliograph::gpu

#define VK_CHECK(call) ::heliograph::gpu::checkVk((call), #call, __FILE__, __LINE__)
