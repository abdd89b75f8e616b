// GPU textures and the pool that owns them (the seed's cubemap-aware TexturePool).
//
// Entries know their dimension (D2 or Cube), mip count and exact byte size (six faces and the
// whole mip chain for a cube). Textures are handed out as shared_ptr: whoever holds one keeps it
// alive (keep-alive lives with the consumer, the seed's lesson about textures reclaimed under a
// live Environment). When the last reference drops, a 2D texture goes back to the free list
// keyed by (width, height, format, mips, usage) for reuse; a cubemap is destroyed at once: its
// six-face, whole-chain shape is allocated once per environment and would only pin memory.
// The pool enforces a byte budget (by default the device-local heap, 2 GiB on lavapipe) and
// refuses an allocation that would not fit with a BudgetError instead of failing inside Vulkan.
#pragma once

#include "pipeline/gpu/device.h"

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <tuple>
#include <vector>

namespace heliograph::gpu {

enum class TextureDimension { D2, Cube };

struct TextureDesc {
    TextureDimension dimension = TextureDimension::D2;
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    VkFormat format = VK_FORMAT_R32G32B32A32_SFLOAT;
    std::uint32_t mipCount = 1;
    VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT;
    std::uint32_t layers() const { return dimension == TextureDimension::Cube ? 6u : 1u; }
};

class BudgetError : public std::runtime_error {
public:
    BudgetError(std::uint64_t requested, std::uint64_t inUse, std::uint64_t budget);
    std::uint64_t requested, inUse, budget;
};

// Bytes per texel of the formats the project uses; throws for others.
std::uint32_t formatTexelBytes(VkFormat format);
// Full mip count of a size (log2(max(w,h)) + 1).
std::uint32_t fullMipCount(std::uint32_t width, std::uint32_t height);
// Exact byte size: texel bytes x layers x the sum over the mip chain.
std::uint64_t textureByteSize(const TextureDesc& desc);

class Texture {
public:
    ~Texture();
    Texture(const Texture&) = delete;
    Texture& operator=(const Texture&) = delete;

    const TextureDesc& desc() const { return desc_; }
    VkImage image() const { return image_; }
    VkImageView view() const { return view_; }  // sampled view: 2D or Cube, all mips
    std::uint64_t byteSize() const { return byteSize_; }

    // One face of one mip as a 2D view (the seed's create_cube_face_view).
    VkImageView faceView(std::uint32_t face, std::uint32_t mip) const;
    // One mip as a Cube view (the seed's create_cube_mip_view); for D2 a one-mip 2D view.
    VkImageView mipView(std::uint32_t mip) const;
    // One mip as a 2D-array view over all layers, for compute shaders that write every face.
    VkImageView storageView(std::uint32_t mip) const;

private:
    friend class TexturePool;
    Texture() = default;
    VkImageView makeView(VkImageViewType type, std::uint32_t baseMip, std::uint32_t mips, std::uint32_t baseLayer,
                         std::uint32_t layers) const;

    std::shared_ptr<const Device> device_;
    TextureDesc desc_;
    VkImage image_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkImageView view_ = VK_NULL_HANDLE;
    std::uint64_t byteSize_ = 0;
    std::uint64_t allocationSize_ = 0;
    mutable std::mutex viewMutex_;
    mutable std::map<std::tuple<int, std::uint32_t, std::uint32_t>, VkImageView> views_;
};

class TexturePool {
public:
    // budgetBytes 0: the device-local heap size.
    explicit TexturePool(std::shared_ptr<const Device> device, std::uint64_t budgetBytes = 0);
    ~TexturePool();

    std::shared_ptr<const Texture> alloc2D(std::uint32_t width, std::uint32_t height, VkFormat format,
                                           std::uint32_t mipCount, VkImageUsageFlags usage);
    std::shared_ptr<const Texture> allocCubemap(std::uint32_t size, VkFormat format, std::uint32_t mipCount,
                                                VkImageUsageFlags usage);
    std::shared_ptr<const Texture> alloc(const TextureDesc& desc);

    std::uint64_t bytesInUse() const;   // live textures handed out
    std::uint64_t bytesPooled() const;  // 2D textures waiting in the free list
    std::size_t pooledCount() const;
    std::uint64_t budget() const;
    // Would `desc` fit now (counting what trimming the free list would release)?
    bool fits(std::uint64_t bytes) const;
    void trim();  // destroy everything in the free list

private:
    struct State;
    std::shared_ptr<State> state_;
};

}  // namespace heliograph::gpu
