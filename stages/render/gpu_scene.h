// The scene's GPU resources: refined meshes (positions in one vertex stream so the shadow pass
// reads 12 bytes a vertex, everything else in a second) and decoded material textures with
// their samplers, shared between materials that name the same image.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <string>
#include <span>
#include <vector>

#include "formats/scene.h"
#include "pipeline/gpu/buffer.h"
#include "pipeline/gpu/texture_pool.h"
#include "stages/render/backface_clusters.h"

namespace heliograph::render {

// Interleaved second stream: normal, uv, tangent, colour (52 bytes).
struct VertexAttributes {
    glm::vec3 normal;
    glm::vec2 uv;
    glm::vec4 tangent;
    glm::vec4 color;
};
static_assert(sizeof(VertexAttributes) == 52);  // 3+2+4+4 floats

// Vertex and index buffers that several meshes may share (uploadMeshes).
struct MeshBuffers {
    std::shared_ptr<gpu::Buffer> positions;   // vec3 a vertex
    std::shared_ptr<gpu::Buffer> attributes;  // VertexAttributes a vertex
    std::shared_ptr<gpu::Buffer> indices;     // uint32, relative to a mesh's vertexBase
};

// A mesh's place in its buffers: its vertices start at vertexBase, its indices at indexBase.
struct GpuMesh {
    MeshBuffers buffers;
    std::uint32_t vertexBase = 0, indexBase = 0;
    std::vector<scene::TriangleMesh::Range> ranges;
    std::vector<std::vector<TriangleCluster>> clusters;  // per range (backface_clusters.h)
    std::uint32_t vertexCount = 0;
    std::uint64_t triangleCount = 0;
    bool hasColors = false;
    bool doubleSided = false;
    glm::dvec3 center{0.0};  // object-space bounds centre (for sorting blended draws)
    glm::dvec3 lo{0.0}, hi{0.0};  // object-space bounds
};

// Fills missing normals (area-weighted), a missing uv set (zeros), tangents and colours with
// neutral defaults, then uploads.
GpuMesh uploadMesh(std::shared_ptr<const gpu::Device> device, scene::TriangleMesh mesh);
// The same for several meshes into one position, one attribute and one index buffer, so a
// compute pass can fetch any drawn triangle's vertices (the visibility buffer's shading);
// `extraUsage` is added to each buffer's usage (VK_BUFFER_USAGE_STORAGE_BUFFER_BIT for that).
// The buffers exist (16 bytes at least) even for no meshes, so a pass can always bind them.
struct UploadedMeshes {
    std::vector<GpuMesh> meshes;
    MeshBuffers buffers;
};
UploadedMeshes uploadMeshes(std::shared_ptr<const gpu::Device> device, std::vector<scene::TriangleMesh> meshes,
                            VkBufferUsageFlags extraUsage);

// One decoded image in a sampler-ready form (RGBA8, sRGB or linear, full mip chain).
struct GpuTexture {
    std::shared_ptr<const gpu::Texture> texture;
    VkSampler sampler = VK_NULL_HANDLE;
};

class TextureCache {
public:
    TextureCache(std::shared_ptr<const gpu::Device> device, std::shared_ptr<gpu::TexturePool> pool);
    ~TextureCache();
    TextureCache(const TextureCache&) = delete;
    TextureCache& operator=(const TextureCache&) = delete;

    // The texture `ref` names, decoded once per (image, sRGB) and uploaded with mips; null (and a
    // warning appended) when the image is missing or unreadable.
    const GpuTexture* get(const scene::TextureRef& ref, std::vector<std::string>& warnings);
    // A 1x1 white texture for unused slots.
    GpuTexture white();

private:
    VkSampler sampler(scene::Wrap s, scene::Wrap t);
    // texels: w * h RGBA texels of `format` (RGBA8 UNORM / SRGB, or RGBA16F).
    std::shared_ptr<const gpu::Texture> upload(std::span<const std::uint8_t> texels, std::uint32_t w, std::uint32_t h,
                                               VkFormat format);

    std::shared_ptr<const gpu::Device> device_;
    std::shared_ptr<gpu::TexturePool> pool_;
    std::map<std::string, std::unique_ptr<GpuTexture>> textures_;  // key: source + srgb + wraps
    std::map<std::string, bool> failed_;
    std::map<std::pair<int, int>, VkSampler> samplers_;
    std::shared_ptr<const gpu::Texture> white_;
};

}  // namespace heliograph::render
