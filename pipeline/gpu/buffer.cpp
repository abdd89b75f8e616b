#include "pipeline/gpu/buffer.h"

#include "pipeline/gpu/host_memory.h"
#include "pipeline/gpu/vk_check.h"

namespace heliograph::gpu {

Buffer::Buffer(std::shared_ptr<const Device> device, VkDeviceSize size, VkBufferUsageFlags usage)
    : device_(std::move(device)), size_(size) {
    VkBufferCreateInfo bi{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    bi.size = size;
    bi.usage = usage;
    bi.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VK_CHECK(vkCreateBuffer(device_->handle(), &bi, nullptr, &buffer_));
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device_->handle(), buffer_, &req);
    VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    ai.allocationSize = req.size;
    ai.memoryTypeIndex = device_->memoryType(
        req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    try {
        VK_CHECK(vkAllocateMemory(device_->handle(), &ai, nullptr, &memory_));
        VK_CHECK(vkBindBufferMemory(device_->handle(), buffer_, memory_, 0));
        VK_CHECK(vkMapMemory(device_->handle(), memory_, 0, VK_WHOLE_SIZE, 0, &mapped_));
        adviseHugePages(*device_, memory_, ai.memoryTypeIndex, ai.allocationSize, mapped_);
    } catch (...) {
        if (memory_) vkFreeMemory(device_->handle(), memory_, nullptr);
        vkDestroyBuffer(device_->handle(), buffer_, nullptr);
        throw;
    }
}

Buffer::~Buffer() {
    if (mapped_) vkUnmapMemory(device_->handle(), memory_);
    vkDestroyBuffer(device_->handle(), buffer_, nullptr);
    vkFreeMemory(device_->handle(), memory_, nullptr);
}

}  // namespace heliograph::gpu
