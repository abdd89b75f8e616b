#include "stages/render/gpu_scene.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "formats/image/image_reader.h"
#include "pipeline/core/error.h"
#include "pipeline/gpu/compute.h"
#include "pipeline/gpu/vk_check.h"

namespace heliograph::render {

namespace {

template <typename T>
std::unique_ptr<gpu::Buffer> makeBuffer(const std::shared_ptr<const gpu::Device>& device, const std::vector<T>& data,
                                        VkBufferUsageFlags usage) {
    auto b = std::make_unique<gpu::Buffer>(device, std::max<VkDeviceSize>(sizeof(T) * data.size(), 16), usage);
    b->write(std::span<const T>(data));
    return b;
}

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

}  // namespace

std::vector<GpuMesh> uploadMeshes(std::shared_ptr<const gpu::Device> device, std::vector<scene::TriangleMesh> meshes,
                                  VkBufferUsageFlags extraUsage) {
    std::vector<GpuMesh> out(meshes.size());
    std::vector<glm::vec3> positions;
    std::vector<VertexAttributes> attrs;
    std::vector<std::uint32_t> indices;
    for (std::size_t k = 0; k < meshes.size(); ++k) {
        scene::TriangleMesh& m = meshes[k];
        GpuMesh& g = out[k];
        const std::size_t n = m.positions.size();
        if (m.normals.size() != n) fillNormals(m);
        g.vertexBase = static_cast<std::uint32_t>(positions.size());
        g.indexBase = static_cast<std::uint32_t>(indices.size());
        glm::dvec3 lo(1e300), hi(-1e300);
        for (std::size_t i = 0; i < n; ++i) {
            VertexAttributes a;
            a.normal = m.normals[i];
            a.uv = i < m.uvs.size() ? m.uvs[i] : glm::vec2(0.0f);
            a.tangent = i < m.tangents.size() ? m.tangents[i] : glm::vec4(0.0f);
            a.color = i < m.colors.size() ? m.colors[i] : glm::vec4(1.0f);
            attrs.push_back(a);
            lo = glm::min(lo, glm::dvec3(m.positions[i]));
            hi = glm::max(hi, glm::dvec3(m.positions[i]));
        }
        g.center = n ? (lo + hi) * 0.5 : glm::dvec3(0.0);
        g.lo = n ? lo : glm::dvec3(0.0);
        g.hi = n ? hi : glm::dvec3(0.0);
        positions.insert(positions.end(), m.positions.begin(), m.positions.end());
        indices.insert(indices.end(), m.indices.begin(), m.indices.end());
        g.ranges = m.ranges;
        if (g.ranges.empty() && !m.indices.empty())
            g.ranges.push_back({0, static_cast<std::uint32_t>(m.indices.size()), -1});
        for (const auto& r : g.ranges)
            g.clusters.push_back(buildClusters(m.positions, std::span(m.indices).subspan(r.firstIndex, r.indexCount)));
        g.vertexCount = static_cast<std::uint32_t>(n);
        g.triangleCount = m.indices.size() / 3;
        g.hasColors = !m.colors.empty();
        g.doubleSided = m.doubleSided;
        m = scene::TriangleMesh{};  // the copy above is the only one kept on the host until upload
    }
    std::shared_ptr<gpu::Buffer> p = makeBuffer(device, positions, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | extraUsage);
    std::shared_ptr<gpu::Buffer> a = makeBuffer(device, attrs, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | extraUsage);
    std::shared_ptr<gpu::Buffer> i = makeBuffer(device, indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT | extraUsage);
    for (GpuMesh& g : out) g.positions = p, g.attributes = a, g.indices = i;
    return out;
}

GpuMesh uploadMesh(std::shared_ptr<const gpu::Device> device, scene::TriangleMesh m) {
    std::vector<scene::TriangleMesh> one;
    one.push_back(std::move(m));
    return std::move(uploadMeshes(std::move(device), std::move(one), 0).front());
}

// ---------------------------------------------------------------------------------------------

namespace {

std::string extensionFor(const scene::TextureRef& ref) {
    if (ref.mimeType == "image/png") return ".png";
    if (ref.mimeType == "image/jpeg") return ".jpg";
    if (ref.mimeType == "image/webp") return ".webp";
    std::string p = ref.path;
    if (auto b = p.rfind(']'); b != std::string::npos && b + 1 == p.size()) p.pop_back();  // "pkg.usdz[a/b.png]"
    auto dot = p.rfind('.');
    return dot == std::string::npos ? ".png" : p.substr(dot);
}

image::FloatImage decodeBytes(const scene::TextureRef& ref) {
    OIIO::Filesystem::IOMemReader mem(const_cast<std::uint8_t*>(ref.bytes.data()), ref.bytes.size());
    std::string name = "embedded" + extensionFor(ref);
    auto in = OIIO::ImageInput::open(name, nullptr, &mem);
    if (!in) throw InputError(ref.path.empty() ? name : ref.path, "cannot decode embedded image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    image::FloatImage img;
    img.width = spec.width, img.height = spec.height, img.channels = std::min(spec.nchannels, 4);
    if (img.width <= 0 || img.height <= 0 || img.width > 16384 || img.height > 16384)
        throw InputError(ref.path.empty() ? name : ref.path, "embedded image has an unusable size");
    img.pixels.resize(std::size_t(img.width) * img.height * img.channels);
    if (!in->read_image(0, 0, 0, img.channels, OIIO::TypeDesc::FLOAT, img.pixels.data()) || in->has_error())
        throw InputError(ref.path.empty() ? name : ref.path, "cannot decode embedded image: " + in->geterror());
    return img;
}

}  // namespace

DecodedImage decodeTexture(const scene::TextureRef& ref) {
    image::FloatImage img = ref.bytes.empty() ? image::readImage(ref.path) : decodeBytes(ref);
    DecodedImage d;
    d.width = static_cast<std::uint32_t>(img.width);
    d.height = static_cast<std::uint32_t>(img.height);
    d.rgba8.resize(std::size_t(d.width) * d.height * 4);
    const int ch = img.channels;
    auto q = [](float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
    for (std::size_t i = 0, n = std::size_t(d.width) * d.height; i < n; ++i) {
        const float* p = img.pixels.data() + i * ch;
        std::uint8_t* o = d.rgba8.data() + i * 4;
        if (ch <= 2) {
            o[0] = o[1] = o[2] = q(p[0]);
            o[3] = ch == 2 ? q(p[1]) : 255;
        } else {
            o[0] = q(p[0]), o[1] = q(p[1]), o[2] = q(p[2]);
            o[3] = ch == 4 ? q(p[3]) : 255;
        }
    }
    return d;
}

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

std::shared_ptr<const gpu::Texture> TextureCache::upload(const std::vector<std::uint8_t>& rgba8, std::uint32_t w,
                                                         std::uint32_t h, bool srgb) {
    const std::uint32_t mips = gpu::fullMipCount(w, h);
    auto tex =
        pool_->alloc2D(w, h, srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM, mips,
                       VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
    gpu::Buffer staging(device_, rgba8.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    staging.write(std::span<const std::uint8_t>(rgba8));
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
    if (!white_) white_ = upload(std::vector<std::uint8_t>(4, 255), 1, 1, false);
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
            DecodedImage img = decodeTexture(ref);
            tex = upload(img.rgba8, img.width, img.height, ref.srgb);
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
