#include "pipeline/gpu/device.h"

#include "pipeline/core/error.h"

#include "pipeline/gpu/vk_check.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace heliograph::gpu {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

bool envFlag(const char* name) {
    const char* v = std::getenv(name);
    return v && *v && std::strcmp(v, "0") != 0;
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

const char* typeName(VkPhysicalDeviceType t) {
    switch (t) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete";
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated";
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual";
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return "cpu";
        default: return "other";
    }
}

bool layerAvailable(const char* name) {
    std::uint32_t n = 0;
    VK_CHECK(vkEnumerateInstanceLayerProperties(&n, nullptr));
    std::vector<VkLayerProperties> layers(n);
    VK_CHECK(vkEnumerateInstanceLayerProperties(&n, layers.data()));
    return std::any_of(layers.begin(), layers.end(),
                       [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

bool instanceExtensionAvailable(const char* name) {
    std::uint32_t n = 0;
    VK_CHECK(vkEnumerateInstanceExtensionProperties(nullptr, &n, nullptr));
    std::vector<VkExtensionProperties> exts(n);
    VK_CHECK(vkEnumerateInstanceExtensionProperties(nullptr, &n, exts.data()));
    return std::any_of(exts.begin(), exts.end(),
                       [&](const VkExtensionProperties& e) { return std::strcmp(e.extensionName, name) == 0; });
}

VkInstance createInstance(bool validation) {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "heliograph";
    app.applicationVersion = VK_MAKE_VERSION(0, 1, 0);
    app.pEngineName = "heliograph";
    app.apiVersion = VK_API_VERSION_1_3;
    std::vector<const char*> layers, extensions;
    if (validation) {
        layers.push_back(kValidationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    VkInstanceCreateInfo ci{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    ci.pApplicationInfo = &app;
    ci.enabledLayerCount = static_cast<std::uint32_t>(layers.size());
    ci.ppEnabledLayerNames = layers.data();
    ci.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
    ci.ppEnabledExtensionNames = extensions.data();
    VkInstance instance = VK_NULL_HANDLE;
    VK_CHECK(vkCreateInstance(&ci, nullptr, &instance));
    return instance;
}

std::vector<PhysicalDeviceInfo> describe(VkInstance instance, std::vector<VkPhysicalDevice>* handles) {
    std::uint32_t n = 0;
    VK_CHECK(vkEnumeratePhysicalDevices(instance, &n, nullptr));
    std::vector<VkPhysicalDevice> devices(n);
    VK_CHECK(vkEnumeratePhysicalDevices(instance, &n, devices.data()));
    std::vector<PhysicalDeviceInfo> out;
    for (std::uint32_t i = 0; i < n; ++i) {
        VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
        VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
        props.pNext = &driver;
        vkGetPhysicalDeviceProperties2(devices[i], &props);
        out.push_back({i, props.properties.deviceName, typeName(props.properties.deviceType), driver.driverName,
                       driver.driverInfo, props.properties.apiVersion});
    }
    if (handles) *handles = std::move(devices);
    return out;
}

}  // namespace

std::vector<PhysicalDeviceInfo> listPhysicalDevices() {
    VkInstance instance = createInstance(false);
    auto out = describe(instance, nullptr);
    vkDestroyInstance(instance, nullptr);
    return out;
}

std::uint32_t choosePhysicalDevice(const std::vector<PhysicalDeviceInfo>& devices, const std::string& selector) {
    if (devices.empty()) throw std::invalid_argument("no Vulkan device found (is mesa-vulkan-drivers installed?)");
    auto available = [&] {
        std::string s;
        for (const auto& d : devices) s += (s.empty() ? "" : ", ") + std::to_string(d.index) + ": " + d.name;
        return s;
    };
    if (!selector.empty()) {
        bool numeric = std::all_of(selector.begin(), selector.end(), [](unsigned char c) { return std::isdigit(c); });
        if (numeric) {
            unsigned long idx = std::stoul(selector);
            if (idx < devices.size()) return static_cast<std::uint32_t>(idx);
        } else {
            for (const auto& d : devices)
                if (lower(d.name).find(lower(selector)) != std::string::npos) return d.index;
        }
        throw std::invalid_argument("no Vulkan device matches '" + selector + "' (available: " + available() + ")");
    }
    for (const char* preferred : {"discrete", "integrated", "virtual"})
        for (const auto& d : devices)
            if (d.type == preferred) return d.index;
    return devices.front().index;
}

VKAPI_ATTR VkBool32 VKAPI_CALL Device::onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                 VkDebugUtilsMessageTypeFlagsEXT,
                                                 const VkDebugUtilsMessengerCallbackDataEXT* data, void* self) {
    auto* device = static_cast<Device*>(self);
    if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
        device->validationErrors_++;
        std::fprintf(stderr, "vulkan validation error: %s\n", data->pMessage);
    } else if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
        device->validationWarnings_++;
        std::fprintf(stderr, "vulkan validation warning: %s\n", data->pMessage);
    }
    return VK_FALSE;
}

std::shared_ptr<Device> Device::create(const DeviceOptions& options) {
    std::shared_ptr<Device> d(new Device());
    bool validation = options.validation || envFlag("HELIOGRAPH_VALIDATION");
    // Validation is a development aid: when the layer is not installed we run without it.
    if (validation && !(layerAvailable(kValidationLayer) &&
                        instanceExtensionAvailable(VK_EXT_DEBUG_UTILS_EXTENSION_NAME)))
        validation = false;
    d->instance_ = createInstance(validation);
    if (validation) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(d->instance_, "vkCreateDebugUtilsMessengerEXT"));
        VkDebugUtilsMessengerCreateInfoEXT mi{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
        mi.messageSeverity =
            VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
        mi.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
        mi.pfnUserCallback = &Device::onMessage;
        mi.pUserData = d.get();
        VK_CHECK(create(d->instance_, &mi, nullptr, &d->messenger_));
    }

    std::vector<VkPhysicalDevice> handles;
    auto infos = describe(d->instance_, &handles);
    std::string selector = options.selector, origin = "--device";
    if (selector.empty())
        if (const char* env = std::getenv("HELIOGRAPH_DEVICE")) selector = env, origin = "HELIOGRAPH_DEVICE";
    std::uint32_t chosen = 0;
    try {
        chosen = choosePhysicalDevice(infos, selector);
    } catch (const std::invalid_argument& e) {
        // A selector that matches nothing is the user's mistake (exit 2), not a failure.
        if (selector.empty()) throw;
        throw InputError(origin, e.what());
    }
    d->physical_ = handles[chosen];
    d->info_ = infos[chosen];
    vkGetPhysicalDeviceProperties(d->physical_, &d->properties_);
    vkGetPhysicalDeviceMemoryProperties(d->physical_, &d->memoryProperties_);

    std::uint32_t nq = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(d->physical_, &nq, nullptr);
    std::vector<VkQueueFamilyProperties> families(nq);
    vkGetPhysicalDeviceQueueFamilyProperties(d->physical_, &nq, families.data());
    bool found = false;
    for (std::uint32_t i = 0; i < nq && !found; ++i) {
        const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
        if ((families[i].queueFlags & need) == need) {
            d->queueFamily_ = i;
            found = true;
        }
    }
    if (!found) throw GpuError("device " + d->info_.name + " has no graphics+compute queue", VK_ERROR_FEATURE_NOT_PRESENT);

    float priority = 1.0f;
    VkDeviceQueueCreateInfo qi{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    qi.queueFamilyIndex = d->queueFamily_;
    qi.queueCount = 1;
    qi.pQueuePriorities = &priority;

    // Features the bake and the renderer rely on; all are core in Vulkan 1.3.
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    f13.dynamicRendering = VK_TRUE;
    f13.synchronization2 = VK_TRUE;
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    features.pNext = &f13;
    VkPhysicalDeviceFeatures supported{};
    vkGetPhysicalDeviceFeatures(d->physical_, &supported);
    features.features.samplerAnisotropy = supported.samplerAnisotropy;
    features.features.imageCubeArray = supported.imageCubeArray;
    features.features.shaderStorageImageWriteWithoutFormat = supported.shaderStorageImageWriteWithoutFormat;
    // gl_PrimitiveID in a fragment shader (the renderer's visibility buffer) needs the Geometry
    // capability, which this feature enables; without it the renderer shades forward.
    features.features.geometryShader = supported.geometryShader;
    d->enabledFeatures_ = features.features;

    VkDeviceCreateInfo di{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    di.pNext = &features;
    di.queueCreateInfoCount = 1;
    di.pQueueCreateInfos = &qi;
    VK_CHECK(vkCreateDevice(d->physical_, &di, nullptr, &d->device_));
    vkGetDeviceQueue(d->device_, d->queueFamily_, 0, &d->queue_);

    VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pi.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pi.queueFamilyIndex = d->queueFamily_;
    VK_CHECK(vkCreateCommandPool(d->device_, &pi, nullptr, &d->commandPool_));
    return d;
}

Device::~Device() {
    if (device_) {
        vkDeviceWaitIdle(device_);
        if (commandPool_) vkDestroyCommandPool(device_, commandPool_, nullptr);
        vkDestroyDevice(device_, nullptr);
    }
    if (messenger_) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        destroy(instance_, messenger_, nullptr);
    }
    if (instance_) vkDestroyInstance(instance_, nullptr);
}

std::uint32_t Device::memoryType(std::uint32_t typeBits, VkMemoryPropertyFlags flags) const {
    for (std::uint32_t i = 0; i < memoryProperties_.memoryTypeCount; ++i)
        if ((typeBits & (1u << i)) && (memoryProperties_.memoryTypes[i].propertyFlags & flags) == flags) return i;
    throw GpuError("no memory type with the required properties on " + info_.name, VK_ERROR_FEATURE_NOT_PRESENT);
}

std::uint64_t Device::deviceLocalHeapBytes() const {
    std::uint64_t best = 0;
    for (std::uint32_t i = 0; i < memoryProperties_.memoryHeapCount; ++i)
        if (memoryProperties_.memoryHeaps[i].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT)
            best = std::max<std::uint64_t>(best, memoryProperties_.memoryHeaps[i].size);
    return best;
}

double Device::timestampPeriodNs() const { return properties_.limits.timestampPeriod; }

void Device::submitAndWait(const std::function<void(VkCommandBuffer)>& record) const {
    std::lock_guard<std::mutex> lock(submitMutex_);
    VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    ai.commandPool = commandPool_;
    ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ai.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VK_CHECK(vkAllocateCommandBuffers(device_, &ai, &cmd));
    VkFence fence = VK_NULL_HANDLE;
    try {
        VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
        VK_CHECK(vkBeginCommandBuffer(cmd, &bi));
        record(cmd);
        VK_CHECK(vkEndCommandBuffer(cmd));
        VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        VK_CHECK(vkCreateFence(device_, &fi, nullptr, &fence));
        VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
        si.commandBufferCount = 1;
        si.pCommandBuffers = &cmd;
        VK_CHECK(vkQueueSubmit(queue_, 1, &si, fence));
        VK_CHECK(vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX));
    } catch (...) {
        if (fence) vkDestroyFence(device_, fence, nullptr);
        vkFreeCommandBuffers(device_, commandPool_, 1, &cmd);
        throw;
    }
    vkDestroyFence(device_, fence, nullptr);
    vkFreeCommandBuffers(device_, commandPool_, 1, &cmd);
}

}  // namespace heliograph::gpu
