#include "stages/render/gpu_scene.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "stages/render/texture_decode.h"
#include "pipeline/core/error.h"
#include "pipeline/gpu/compute.h"
#include "pipeline/gpu/vk_check.h"

namespace heliograph::render {

namespace {

void fillNormals(scene::TriangleMesh& m) {
    m.normals.assign(m.positions.size(), glm::vec3(0.0f));
    for (std::size_t i = 0; i + 2 < m.indices.size(); i += 3) {
        std::uint32_t a = m.indices[i], b = m.indices[i + 1], c = m.indices[i + 2];
        // The cross product's length is twice the area: an area-weighted average.
        glm::vec3 n = glm::cross(m.positions[b] - m.positions[a], m.positions[c] - m.positions[a]);
        m.normals[a] += n, m.normals[b] += n, m.normals[c] += n;
    }
    for (auto& n : m.normals) n = glm::length(n) > 0.0f ? glm::normalize(n) : glm::vec3(0, 0, 1);
}

// Mesh m's vertices and indices into the mapped buffers at g's bases, and g's bounds, ranges
// and clusters from them.
void writeMesh(scene::TriangleMesh& m, GpuMesh& g, glm::vec3* positions, VertexAttributes* attributes,
               std::uint32_t* indices) {
    const std::size_t n = m.positions.size();
    if (m.normals.size() != n) fillNormals(m);
    glm::dvec3 lo(1e300), hi(-1e300);
    for (std::size_t i = 0; i < n; ++i) {
        attributes[i] = {.normal = m.normals[i],
                         .uv = i < m.uvs.size() ? m.uvs[i] : glm::vec2(0.0f),
                         .tangent = i < m.tangents.size() ? m.tangents[i] : glm::vec4(0.0f),
                         .color = i < m.colors.size() ? m.colors[i] : glm::vec4(1.0f)};
        const glm::dvec3 p(m.positions[i]);
        if (std::isfinite(p.x + p.y + p.z)) lo = glm::min(lo, p), hi = glm::max(hi, p);
    }
    const bool bounded = lo.x <= hi.x;
    g.center = bounded ? (lo + hi) * 0.5 : glm::dvec3(0.0);
    g.lo = bounded ? lo : glm::dvec3(0.0);
    g.hi = bounded ? hi : glm::dvec3(0.0);
    std::copy(m.positions.begin(), m.positions.end(), positions);
    std::copy(m.indices.begin(), m.indices.end(), indices);
    g.ranges = m.ranges;
    if (g.ranges.empty() && !m.indices.empty()) g.ranges.push_back({0, static_cast<std::uint32_t>(m.indices.size()), -1});
    for (const auto& r : g.ranges)
        g.clusters.push_back(buildClusters(m.positions, std::span(m.indices).subspan(r.firstIndex, r.indexCount)));
    g.vertexCount = static_cast<std::uint32_t>(n);
    g.triangleCount = m.indices.size() / 3;
    g.hasColors = !m.colors.empty();
    g.doubleSided = m.doubleSided;
}

}  // namespace

UploadedMeshes uploadMeshes(std::shared_ptr<const gpu::Device> device, std::vector<scene::TriangleMesh> meshes,
                            VkBufferUsageFlags extraUsage) {
    // Sizes first: each mesh is written straight into the (host-visible) buffers and then freed,
    // so the scene is never held twice on the host (a 10^7-triangle mesh is ~1.4 GB of buffers).
    std::size_t vertices = 0, indices = 0;
    for (const scene::TriangleMesh& m : meshes) vertices += m.positions.size(), indices += m.indices.size();
    auto buffer = [&](VkDeviceSize bytes, VkBufferUsageFlags usage) {
        return std::make_shared<gpu::Buffer>(device, std::max<VkDeviceSize>(bytes, 16), usage | extraUsage);
    };
    MeshBuffers buffers{buffer(sizeof(glm::vec3) * vertices, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT),
                        buffer(sizeof(VertexAttributes) * vertices, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT),
                        buffer(sizeof(std::uint32_t) * indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT)};
    auto* positions = static_cast<glm::vec3*>(buffers.positions->mapped());
    auto* attributes = static_cast<VertexAttributes*>(buffers.attributes->mapped());
    auto* indexData = static_cast<std::uint32_t*>(buffers.indices->mapped());
    std::vector<GpuMesh> out(meshes.size());
    std::uint32_t vertexBase = 0, indexBase = 0;
    for (std::size_t k = 0; k < meshes.size(); ++k) {
        GpuMesh& g = out[k];
        g.buffers = buffers;
        g.vertexBase = vertexBase, g.indexBase = indexBase;
        writeMesh(meshes[k], g, positions + vertexBase, attributes + vertexBase, indexData + indexBase);
        vertexBase += g.vertexCount;
        indexBase += std::uint32_t(3 * g.triangleCount);
        meshes[k] = scene::TriangleMesh{};
    }
    return {std::move(out), std::move(buffers)};
}

GpuMesh uploadMesh(std::shared_ptr<const gpu::Device> device, scene::TriangleMesh m) {
    std::vector<scene::TriangleMesh> one;
    one.push_back(std::move(m));
    return std::move(uploadMeshes(std::move(device), std::move(one), 0).meshes.front());
}

// ---------------------------------------------------------------------------------------------

// ---------------------------------------------------------------------------------------------

TextureCache::TextureCache(std::shared_ptr<const gpu::Device> device, std::shared_ptr<gpu::TexturePool> pool)
    : device_(std::move(device)), pool_(std::move(pool)) {}

TextureCache::~TextureCache() {
    for (auto& [k, s] : samplers_) vkDestroySampler(device_->handle(), s, nullptr);
}

VkSampler TextureCache::sampler(scene::Wrap s, scene::Wrap t) {
    auto key = std::make_pair(int(s), int(t));
    if (auto it = samplers_.find(key); it != samplers_.end()) return it->second;
    auto mode = [](scene::Wrap w) {
        switch (w) {
            case scene::Wrap::Clamp:
                return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
            case scene::Wrap::Mirror:
                return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
            case scene::Wrap::Black:
                return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
            default:
                return VK_SAMPLER_ADDRESS_MODE_REPEAT;
        }
    };
    VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    si.magFilter = si.minFilter = VK_FILTER_LINEAR;
    si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
    si.addressModeU = mode(s);
    si.addressModeV = mode(t);
    si.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    si.maxLod = VK_LOD_CLAMP_NONE;
    si.borderColor = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
    VkSampler out = VK_NULL_HANDLE;
    VK_CHECK(vkCreateSampler(device_->handle(), &si, nullptr, &out));
    return samplers_[key] = out;
}

std::shared_ptr<const gpu::Texture> TextureCache::upload(std::span<const std::uint8_t> texels, std::uint32_t w,
                                                         std::uint32_t h, VkFormat format) {
    const std::uint32_t mips = gpu::fullMipCount(w, h);
    auto tex =
        pool_->alloc2D(w, h, format, mips,
                       VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
    gpu::Buffer staging(device_, texels.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    staging.write(texels);
    device_->submitAndWait([&](VkCommandBuffer cmd) {
        gpu::imageBarrier(cmd, *tex, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
        gpu::copyBufferToTexture(cmd, staging, 0, *tex, 0);
        // The mip chain by successive linear blits (each mip from the one above; sRGB textures
        // are filtered in linear light by the blit's format conversion).
        for (std::uint32_t m = 1; m < mips; ++m) {
            gpu::imageBarrier(cmd, *tex, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                              int(m - 1));
            VkImageBlit b{};
            b.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, m - 1, 0, 1};
            b.srcOffsets[1] = {int(std::max(1u, w >> (m - 1))), int(std::max(1u, h >> (m - 1))), 1};
            b.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, m, 0, 1};
            b.dstOffsets[1] = {int(std::max(1u, w >> m)), int(std::max(1u, h >> m)), 1};
            vkCmdBlitImage(cmd, tex->image(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, tex->image(),
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &b, VK_FILTER_LINEAR);
            gpu::imageBarrier(cmd, *tex, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                              int(m - 1));
        }
        gpu::imageBarrier(cmd, *tex, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                          int(mips - 1));
    });
    return tex;
}

GpuTexture TextureCache::white() {
    const std::uint8_t one[4] = {255, 255, 255, 255};
    if (!white_) white_ = upload(one, 1, 1, VK_FORMAT_R8G8B8A8_UNORM);
    return {white_, sampler(scene::Wrap::Repeat, scene::Wrap::Repeat)};
}

const GpuTexture* TextureCache::get(const scene::TextureRef& ref, std::vector<std::string>& warnings) {
    if (!ref.valid()) return nullptr;
    std::string source = ref.bytes.empty()
                             ? ref.path
                             : fmt::format("{}#{:016x}", ref.path,
                                           std::hash<std::string_view>{}(std::string_view(
                                               reinterpret_cast<const char*>(ref.bytes.data()), ref.bytes.size())));
    std::string key = fmt::format("{}|{}|{}|{}", source, ref.srgb, int(ref.wrapS), int(ref.wrapT));
    if (auto it = textures_.find(key); it != textures_.end()) return it->second.get();
    if (failed_.count(source)) return nullptr;
    // Another wrap mode of an image already decoded shares its texture.
    std::shared_ptr<const gpu::Texture> tex;
    std::string imageKey = fmt::format("{}|{}", source, ref.srgb);
    for (auto& [k, t] : textures_)
        if (k.rfind(imageKey + "|", 0) == 0) tex = t->texture;
    if (!tex) {
        try {
            const std::uint32_t maxSide =
                std::min(kMaxTextureSide, device_->properties().limits.maxImageDimension2D);
            DecodedImage img = decodeTexture(ref, maxSide);
            if (img.width != img.sourceWidth || img.height != img.sourceHeight)
                warnings.push_back(fmt::format("texture {} ({}x{}) is reduced to {}x{} for rendering (at most {} "
                                               "texels a side)",
                                               ref.path.empty() ? std::string("(embedded)") : ref.path,
                                               img.sourceWidth, img.sourceHeight, img.width, img.height, maxSide));
            if (!img.rgba16f.empty())
                tex = upload({reinterpret_cast<const std::uint8_t*>(img.rgba16f.data()), img.rgba16f.size() * 2},
                             img.width, img.height, VK_FORMAT_R16G16B16A16_SFLOAT);
            else
                tex = upload(img.rgba8, img.width, img.height,
                             ref.srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM);
        } catch (const InputError& e) {
            warnings.push_back(fmt::format("texture {} is unusable ({}); the material uses its factor instead",
                                           ref.path.empty() ? std::string("(embedded)") : ref.path, e.what()));
            failed_[source] = true;
            return nullptr;
        }
    }
    auto g = std::make_unique<GpuTexture>(GpuTexture{tex, sampler(ref.wrapS, ref.wrapT)});
    return (textures_[key] = std::move(g)).get();
}

}  // namespace heliograph::render
