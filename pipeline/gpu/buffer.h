// Host-visible buffers for uploads, readbacks and small tables read by shaders.
#pragma once

#include "pipeline/gpu/device.h"

#include <cstdint>
#include <cstring>
#include <memory>
#include <span>

namespace heliograph::gpu {

class Buffer {
public:
    Buffer(std::shared_ptr<const Device> device, VkDeviceSize size, VkBufferUsageFlags usage);
    ~Buffer();
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;

    VkBuffer handle() const { return buffer_; }
    VkDeviceSize size() const { return size_; }
    void* mapped() const { return mapped_; }

    template <typename T>
    void write(std::span<const T> data, VkDeviceSize offset = 0) {
        std::memcpy(static_cast<std::uint8_t*>(mapped_) + offset, data.data(), data.size_bytes());
    }

private:
    std::shared_ptr<const Device> device_;
    VkBuffer buffer_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkDeviceSize size_ = 0;
    void* mapped_ = nullptr;
};

}  // namespace heliograph::gpu
