#include "pipeline/gpu/texture_pool.h"

#include "pipeline/gpu/host_memory.h"

#include "pipeline/gpu/vk_check.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>

namespace heliograph::gpu {

BudgetError::BudgetError(std::uint64_t req, std::uint64_t used, std::uint64_t limit)
    : std::runtime_error(fmt::format("needs {:.1f} MiB of GPU memory but only {:.1f} MiB of the {:.1f} MiB budget "
                                     "is free",
                                     req / 1048576.0, (limit > used ? limit - used : 0) / 1048576.0,
                                     limit / 1048576.0)),
      requested(req),
      inUse(used),
      budget(limit) {}

std::uint32_t formatTexelBytes(VkFormat format) {
    switch (format) {
        case VK_FORMAT_R8G8B8A8_UNORM:
        case VK_FORMAT_R8G8B8A8_SRGB:
        case VK_FORMAT_B8G8R8A8_UNORM:
        case VK_FORMAT_B8G8R8A8_SRGB:
        case VK_FORMAT_R16G16_SFLOAT:
        case VK_FORMAT_R32_SFLOAT:
        case VK_FORMAT_R32_UINT:
        case VK_FORMAT_D32_SFLOAT:
        case VK_FORMAT_B10G11R11_UFLOAT_PACK32:
            return 4;
        case VK_FORMAT_R16G16B16A16_SFLOAT:
        case VK_FORMAT_R32G32_SFLOAT:
            return 8;
        case VK_FORMAT_R32G32B32A32_SFLOAT:
            return 16;
        case VK_FORMAT_R16_SFLOAT:
            return 2;
        default:
            throw std::invalid_argument(fmt::format("texture format {} is not used by heliograph",
                                                    static_cast<int>(format)));
    }
}

std::uint32_t fullMipCount(std::uint32_t width, std::uint32_t height) {
    return static_cast<std::uint32_t>(std::bit_width(std::max(1u, std::max(width, height))));
}

std::uint64_t textureByteSize(const TextureDesc& d) {
    std::uint64_t texels = 0;
    for (std::uint32_t m = 0; m < d.mipCount; ++m)
        texels += std::uint64_t(std::max(1u, d.width >> m)) * std::max(1u, d.height >> m);
    return texels * d.layers() * formatTexelBytes(d.format);
}

// ---------------------------------------------------------------------------------------------

Texture::~Texture() {
    VkDevice dev = device_->handle();
    for (auto& [key, v] : views_) vkDestroyImageView(dev, v, nullptr);
    if (view_) vkDestroyImageView(dev, view_, nullptr);
    if (image_) vkDestroyImage(dev, image_, nullptr);
    if (memory_) vkFreeMemory(dev, memory_, nullptr);
}

VkImageView Texture::makeView(VkImageViewType type, std::uint32_t baseMip, std::uint32_t mips,
                              std::uint32_t baseLayer, std::uint32_t layers) const {
    VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    vi.image = image_;
    vi.viewType = type;
    vi.format = desc_.format;
    vi.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, baseMip, mips, baseLayer, layers};
    VkImageView v = VK_NULL_HANDLE;
    VK_CHECK(vkCreateImageView(device_->handle(), &vi, nullptr, &v));
    return v;
}

VkImageView Texture::faceView(std::uint32_t face, std::uint32_t mip) const {
    std::lock_guard<std::mutex> lock(viewMutex_);
    auto key = std::make_tuple(0, face, mip);
    auto it = views_.find(key);
    if (it != views_.end()) return it->second;
    return views_[key] = makeView(VK_IMAGE_VIEW_TYPE_2D, mip, 1, face, 1);
}

VkImageView Texture::mipView(std::uint32_t mip) const {
    std::lock_guard<std::mutex> lock(viewMutex_);
    auto key = std::make_tuple(1, 0u, mip);
    auto it = views_.find(key);
    if (it != views_.end()) return it->second;
    bool cube = desc_.dimension == TextureDimension::Cube;
    return views_[key] = makeView(cube ? VK_IMAGE_VIEW_TYPE_CUBE : VK_IMAGE_VIEW_TYPE_2D, mip, 1, 0, desc_.layers());
}

VkImageView Texture::storageView(std::uint32_t mip) const {
    std::lock_guard<std::mutex> lock(viewMutex_);
    auto key = std::make_tuple(2, 0u, mip);
    auto it = views_.find(key);
    if (it != views_.end()) return it->second;
    return views_[key] = makeView(VK_IMAGE_VIEW_TYPE_2D_ARRAY, mip, 1, 0, desc_.layers());
}

// ---------------------------------------------------------------------------------------------

struct TexturePool::State {
    std::shared_ptr<const Device> device;
    std::uint64_t budget = 0;
    mutable std::mutex mutex;
    std::uint64_t inUse = 0;
    std::uint64_t pooled = 0;
    using Key = std::tuple<std::uint32_t, std::uint32_t, VkFormat, std::uint32_t, VkImageUsageFlags>;
    std::multimap<Key, std::unique_ptr<Texture>> freeList;

    static Key keyOf(const TextureDesc& d) { return {d.width, d.height, d.format, d.mipCount, d.usage}; }
};

TexturePool::TexturePool(std::shared_ptr<const Device> device, std::uint64_t budgetBytes)
    : state_(std::make_shared<State>()) {
    state_->device = std::move(device);
    // Leave a tenth of the heap for staging buffers, pipelines and alignment padding.
    state_->budget = budgetBytes ? budgetBytes : state_->device->deviceLocalHeapBytes() / 10 * 9;
}

TexturePool::~TexturePool() { trim(); }

std::shared_ptr<const Texture> TexturePool::alloc2D(std::uint32_t w, std::uint32_t h, VkFormat format,
                                                    std::uint32_t mips, VkImageUsageFlags usage) {
    return alloc({TextureDimension::D2, w, h, format, mips, usage});
}

std::shared_ptr<const Texture> TexturePool::allocCubemap(std::uint32_t size, VkFormat format, std::uint32_t mips,
                                                         VkImageUsageFlags usage) {
    return alloc({TextureDimension::Cube, size, size, format, mips, usage});
}

std::shared_ptr<const Texture> TexturePool::alloc(const TextureDesc& desc) {
    auto state = state_;
    const std::uint64_t bytes = textureByteSize(desc);
    std::unique_ptr<Texture> tex;
    {
        std::lock_guard<std::mutex> lock(state->mutex);
        if (desc.dimension == TextureDimension::D2) {
            auto it = state->freeList.find(State::keyOf(desc));
            if (it != state->freeList.end()) {
                tex = std::move(it->second);
                state->freeList.erase(it);
                state->pooled -= bytes;
            }
        }
        if (!tex) {
            // Free pooled textures before refusing: they only cache memory.
            if (state->inUse + state->pooled + bytes > state->budget) {
                state->freeList.clear();
                state->pooled = 0;
            }
            if (state->inUse + bytes > state->budget) throw BudgetError(bytes, state->inUse, state->budget);
        }
        state->inUse += bytes;
    }
    if (!tex) {
        try {
            tex.reset(new Texture());
            tex->device_ = state->device;
            tex->desc_ = desc;
            tex->byteSize_ = bytes;
            VkDevice dev = state->device->handle();
            VkImageCreateInfo ii{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
            ii.flags = desc.dimension == TextureDimension::Cube ? VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT : 0;
            ii.imageType = VK_IMAGE_TYPE_2D;
            ii.format = desc.format;
            ii.extent = {desc.width, desc.height, 1};
            ii.mipLevels = desc.mipCount;
            ii.arrayLayers = desc.layers();
            ii.samples = VK_SAMPLE_COUNT_1_BIT;
            ii.tiling = VK_IMAGE_TILING_OPTIMAL;
            ii.usage = desc.usage;
            ii.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
            ii.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
            VK_CHECK(vkCreateImage(dev, &ii, nullptr, &tex->image_));
            VkMemoryRequirements req;
            vkGetImageMemoryRequirements(dev, tex->image_, &req);
            VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
            ai.allocationSize = req.size;
            ai.memoryTypeIndex = state->device->memoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
            VK_CHECK(vkAllocateMemory(dev, &ai, nullptr, &tex->memory_));
            adviseHugePages(*state->device, tex->memory_, ai.memoryTypeIndex, ai.allocationSize);
            VK_CHECK(vkBindImageMemory(dev, tex->image_, tex->memory_, 0));
            tex->allocationSize_ = req.size;
            tex->view_ = tex->makeView(desc.dimension == TextureDimension::Cube ? VK_IMAGE_VIEW_TYPE_CUBE
                                                                                 : VK_IMAGE_VIEW_TYPE_2D,
                                       0, desc.mipCount, 0, desc.layers());
        } catch (...) {
            std::lock_guard<std::mutex> lock(state->mutex);
            state->inUse -= bytes;
            throw;
        }
    }
    Texture* raw = tex.release();
    return std::shared_ptr<const Texture>(raw, [state](const Texture* t) {
        std::unique_ptr<Texture> owned(const_cast<Texture*>(t));
        std::lock_guard<std::mutex> lock(state->mutex);
        state->inUse -= owned->byteSize_;
        if (owned->desc_.dimension == TextureDimension::D2) {
            state->pooled += owned->byteSize_;
            state->freeList.emplace(State::keyOf(owned->desc_), std::move(owned));
        }
    });
}

std::uint64_t TexturePool::bytesInUse() const {
    std::lock_guard<std::mutex> lock(state_->mutex);
    return state_->inUse;
}

std::uint64_t TexturePool::bytesPooled() const {
    std::lock_guard<std::mutex> lock(state_->mutex);
    return state_->pooled;
}

std::size_t TexturePool::pooledCount() const {
    std::lock_guard<std::mutex> lock(state_->mutex);
    return state_->freeList.size();
}

std::uint64_t TexturePool::budget() const { return state_->budget; }

bool TexturePool::fits(std::uint64_t bytes) const {
    std::lock_guard<std::mutex> lock(state_->mutex);
    return state_->inUse + bytes <= state_->budget;
}

void TexturePool::trim() {
    std::lock_guard<std::mutex> lock(state_->mutex);
    state_->freeList.clear();
    state_->pooled = 0;
}

}  // namespace heliograph::gpu
