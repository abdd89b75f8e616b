// The Vulkan device: a headless instance, one physical device chosen by name or index (or the
// HELIOGRAPH_DEVICE environment variable), one queue that does compute, graphics and transfer.
// With validation on (HELIOGRAPH_VALIDATION=1 or DeviceOptions::validation) every message of the
// Khronos validation layer is printed and errors are counted, so tests can assert zero.
#pragma once

#include <vulkan/vulkan.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace heliograph::gpu {

struct DeviceOptions {
    std::string selector;     // name substring or index; empty: $HELIOGRAPH_DEVICE, then automatic
    bool validation = false;  // also enabled by HELIOGRAPH_VALIDATION=1
};

struct PhysicalDeviceInfo {
    std::uint32_t index = 0;
    std::string name;
    std::string type;  // "discrete", "integrated", "virtual", "cpu", "other"
    std::string driverName;
    std::string driverInfo;
    std::uint32_t apiVersion = 0;
};

class Device {
public:
    static std::shared_ptr<Device> create(const DeviceOptions& options = {});
    ~Device();
    Device(const Device&) = delete;
    Device& operator=(const Device&) = delete;

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physical() const { return physical_; }
    VkDevice handle() const { return device_; }
    VkQueue queue() const { return queue_; }
    std::uint32_t queueFamily() const { return queueFamily_; }
    const VkPhysicalDeviceProperties& properties() const { return properties_; }
    const VkPhysicalDeviceMemoryProperties& memoryProperties() const { return memoryProperties_; }
    const PhysicalDeviceInfo& info() const { return info_; }
    bool isCpu() const { return properties_.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU; }
    // The optional features enabled when the device offered them.
    const VkPhysicalDeviceFeatures& enabledFeatures() const { return enabledFeatures_; }

    // Index of a memory type allowed by `typeBits` with all of `flags`; throws if none.
    std::uint32_t memoryType(std::uint32_t typeBits, VkMemoryPropertyFlags flags) const;
    // Size of the largest device-local heap: the budget for textures (2 GiB on lavapipe).
    std::uint64_t deviceLocalHeapBytes() const;
    // Timestamp period in nanoseconds per tick, 0 if the queue cannot time.
    double timestampPeriodNs() const;

    // Records commands into a fresh primary command buffer, submits, and waits.
    void submitAndWait(const std::function<void(VkCommandBuffer)>& record) const;

    bool validationEnabled() const { return messenger_ != VK_NULL_HANDLE; }
    std::uint64_t validationErrors() const { return validationErrors_.load(); }
    std::uint64_t validationWarnings() const { return validationWarnings_.load(); }

private:
    Device() = default;
    static VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                    VkDebugUtilsMessageTypeFlagsEXT types,
                                                    const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                    void* self);

    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    std::uint32_t queueFamily_ = 0;
    VkCommandPool commandPool_ = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties_{};
    VkPhysicalDeviceMemoryProperties memoryProperties_{};
    VkPhysicalDeviceFeatures enabledFeatures_{};
    PhysicalDeviceInfo info_;
    std::atomic<std::uint64_t> validationErrors_{0};
    std::atomic<std::uint64_t> validationWarnings_{0};
    mutable std::mutex submitMutex_;  // the command pool and queue are externally synchronised
};

// Every physical device the loader reports (creates and destroys a temporary instance).
std::vector<PhysicalDeviceInfo> listPhysicalDevices();

// Picks the device `selector` names (index, or case-insensitive name substring); empty selector:
// a discrete GPU, else an integrated one, else whatever exists (lavapipe when it is the only one).
// Throws std::invalid_argument naming the available devices when nothing matches.
std::uint32_t choosePhysicalDevice(const std::vector<PhysicalDeviceInfo>& devices, const std::string& selector);

}  // namespace heliograph::gpu
