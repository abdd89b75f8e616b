// The seed's TexturePool: exact byte sizes for cube and 2D entries, cubemaps kept out of the
// free list, 2D textures reused, and a clean refusal over budget.
#include "pipeline/gpu/texture_pool.h"
#include "tests/support/gpu_fixture.h"

namespace heliograph::test {
namespace {

constexpr VkImageUsageFlags kUsage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT;

class TexturePoolTest : public GpuTest {};

TEST_F(TexturePoolTest, CubeByteSizeCountsSixFacesAndTheWholeChain) {
    gpu::TexturePool pool(device());
    auto cube = pool.allocCubemap(64, VK_FORMAT_R32G32B32A32_SFLOAT, 7, kUsage);
    // 64^2 + 32^2 + ... + 1^2 = 5461 texels per face.
    EXPECT_EQ(cube->byteSize(), 5461ull * 6 * 16);
    EXPECT_EQ(cube->desc().dimension, gpu::TextureDimension::Cube);
    EXPECT_EQ(cube->desc().mipCount, 7u);
    EXPECT_EQ(pool.bytesInUse(), cube->byteSize());
    EXPECT_NE(cube->faceView(3, 2), VK_NULL_HANDLE);
    EXPECT_NE(cube->mipView(1), VK_NULL_HANDLE);
    EXPECT_EQ(cube->faceView(3, 2), cube->faceView(3, 2));  // views are made once
    cube.reset();
    // A cubemap skips the free list: its memory is released at once.
    EXPECT_EQ(pool.bytesInUse(), 0u);
    EXPECT_EQ(pool.bytesPooled(), 0u);
}

TEST_F(TexturePoolTest, TwoDimensionalTexturesArePooledAndReused) {
    gpu::TexturePool pool(device());
    auto lut = pool.alloc2D(512, 512, VK_FORMAT_R16G16_SFLOAT, 1, kUsage);
    EXPECT_EQ(lut->byteSize(), 512ull * 512 * 4);
    VkImage image = lut->image();
    lut.reset();
    EXPECT_EQ(pool.bytesInUse(), 0u);
    EXPECT_EQ(pool.bytesPooled(), 512ull * 512 * 4);
    EXPECT_EQ(pool.pooledCount(), 1u);
    auto again = pool.alloc2D(512, 512, VK_FORMAT_R16G16_SFLOAT, 1, kUsage);
    EXPECT_EQ(again->image(), image);
    EXPECT_EQ(pool.pooledCount(), 0u);
    auto other = pool.alloc2D(256, 512, VK_FORMAT_R16G16_SFLOAT, 1, kUsage);  // another key: a new image
    EXPECT_NE(other->image(), image);
    EXPECT_EQ(pool.bytesInUse(), 512ull * 512 * 4 + 256ull * 512 * 4);
}

TEST_F(TexturePoolTest, RefusesCleanlyOverBudgetAndKeepsWhatItHas) {
    gpu::TexturePool pool(device(), 4ull << 20);  // 4 MiB
    auto a = pool.alloc2D(512, 512, VK_FORMAT_R32G32B32A32_SFLOAT, 1, kUsage);  // exactly 4 MiB
    EXPECT_THROW(pool.allocCubemap(16, VK_FORMAT_R32G32B32A32_SFLOAT, 1, kUsage), gpu::BudgetError);
    EXPECT_EQ(pool.bytesInUse(), 4ull << 20);
    a.reset();
    // Pooled textures are dropped to make room before a refusal.
    auto cube = pool.allocCubemap(128, VK_FORMAT_R32G32B32A32_SFLOAT, 1, kUsage);
    EXPECT_EQ(pool.bytesPooled(), 0u);
    EXPECT_EQ(pool.bytesInUse(), 128ull * 128 * 6 * 16);
}

TEST_F(TexturePoolTest, TexturesOutliveThePoolHandleThatMadeThem) {
    std::shared_ptr<const gpu::Texture> keep;
    {
        gpu::TexturePool pool(device());
        keep = pool.alloc2D(8, 8, VK_FORMAT_R8G8B8A8_UNORM, 1, VK_IMAGE_USAGE_SAMPLED_BIT);
    }
    EXPECT_NE(keep->image(), VK_NULL_HANDLE);  // the consumer's reference keeps it alive
}

}  // namespace
}  // namespace heliograph::test
