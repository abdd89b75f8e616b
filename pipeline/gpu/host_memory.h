// Device memory that is plain host memory (lavapipe) is first touched by a page fault per 4 KiB.
// In virtual machines a fault can cost microseconds (measured here: 32 MiB in ~100 ms, 3 us a
// page, where a 32 MiB memset of touched memory takes 1.5 ms), so a bake that writes ~170 MiB of
// fresh textures spent a third of its time faulting. Advising transparent huge pages over such
// an allocation makes that one fault per 2 MiB.
#pragma once

#include "pipeline/gpu/device.h"

namespace heliograph::gpu {

// On a CPU device and a host-visible memory type, advises huge pages for the 2 MiB-aligned
// interior of `memory` (mapping it briefly when `mapped` is null). A no-op elsewhere, for small
// allocations, and where the kernel refuses: it only changes how the pages arrive.
void adviseHugePages(const Device& device, VkDeviceMemory memory, std::uint32_t memoryTypeIndex, VkDeviceSize size,
                     void* mapped = nullptr);

}  // namespace heliograph::gpu
