#include "pipeline/gpu/host_memory.h"

#include <sys/mman.h>

#include <cstdint>

namespace heliograph::gpu {

void adviseHugePages(const Device& device, VkDeviceMemory memory, std::uint32_t memoryTypeIndex, VkDeviceSize size,
                     void* mapped) {
    constexpr VkDeviceSize kHugePage = VkDeviceSize(2) << 20;
    if (!device.isCpu() || size < 2 * kHugePage) return;
    const VkMemoryPropertyFlags flags = device.memoryProperties().memoryTypes[memoryTypeIndex].propertyFlags;
    if (!(flags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT)) return;
    void* p = mapped;
    if (!p && vkMapMemory(device.handle(), memory, 0, VK_WHOLE_SIZE, 0, &p) != VK_SUCCESS) return;
    const auto begin = (reinterpret_cast<std::uintptr_t>(p) + kHugePage - 1) & ~std::uintptr_t(kHugePage - 1);
    const auto end = (reinterpret_cast<std::uintptr_t>(p) + size) & ~std::uintptr_t(kHugePage - 1);
    if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
    if (!mapped) vkUnmapMemory(device.handle(), memory);
}

}  // namespace heliograph::gpu
