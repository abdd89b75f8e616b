#include "stages/render/material_sets.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <deque>

#include "pipeline/gpu/vk_check.h"
#include "shaders/render/render_interface.h"
#include "stages/render/frame_data.h"

namespace heliograph::render {

namespace gl = gpu_layout;

namespace {

VkDeviceSize alignUp(VkDeviceSize v, VkDeviceSize a) { return (v + a - 1) / a * a; }

// Descriptor writes collected and applied in one vkUpdateDescriptorSets (a deque keeps the
// infos the writes point at where they are).
struct DescriptorWrites {
    std::deque<VkDescriptorBufferInfo> buffers;
    std::deque<VkDescriptorImageInfo> images;
    std::vector<VkWriteDescriptorSet> writes;

    void buffer(VkDescriptorSet set, std::uint32_t binding, VkDescriptorType type, VkBuffer b, VkDeviceSize offset,
                VkDeviceSize range) {
        buffers.push_back({b, offset, range});
        writes.push_back({.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                          .dstSet = set,
                          .dstBinding = binding,
                          .descriptorCount = 1,
                          .descriptorType = type,
                          .pBufferInfo = &buffers.back()});
    }
    void image(VkDescriptorSet set, std::uint32_t binding, VkImageView view, VkSampler sampler) {
        images.push_back({sampler, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
        writes.push_back({.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                          .dstSet = set,
                          .dstBinding = binding,
                          .descriptorCount = 1,
                          .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                          .pImageInfo = &images.back()});
    }
    void apply(VkDevice device) {
        vkUpdateDescriptorSets(device, std::uint32_t(writes.size()), writes.data(), 0, nullptr);
    }
};

void createUniformBuffers(const RenderDevice& r, SceneSets& s, std::size_t draws, std::size_t materials) {
    const VkDeviceSize align = r.device->properties().limits.minUniformBufferOffsetAlignment;
    s.drawStride = alignUp(sizeof(gl::DrawUniforms), align);
    s.materialStride = alignUp(sizeof(gl::MaterialUniforms), align);
    const VkBufferUsageFlags ubo = VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT;
    s.frameUbo = std::make_unique<gpu::Buffer>(r.device, sizeof(gl::FrameUniforms), ubo);
    s.lightsUbo = std::make_unique<gpu::Buffer>(r.device, sizeof(gl::LightUniforms), ubo);
    // The visibility shading reads every draw's slot as a storage buffer.
    s.drawUbo = std::make_unique<gpu::Buffer>(r.device, s.drawStride * std::max<std::size_t>(1, draws),
                                              ubo | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    s.materialUbo = std::make_unique<gpu::Buffer>(r.device, s.materialStride * materials, ubo);
}

// Sets 0-2 and one set 3 per material from a pool of exactly that size.
void allocateSets(const RenderDevice& r, SceneSets& s, std::uint32_t materials) {
    const std::array<VkDescriptorPoolSize, 3> sizes = {
        VkDescriptorPoolSize{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 2 + materials},
        VkDescriptorPoolSize{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1},
        VkDescriptorPoolSize{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, materials * (BINDING_BRDF_LUT + 1)}};
    const VkDescriptorPoolCreateInfo pi{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                        .maxSets = 3 + materials,
                                        .poolSizeCount = std::uint32_t(sizes.size()),
                                        .pPoolSizes = sizes.data()};
    VK_CHECK(vkCreateDescriptorPool(r.device->handle(), &pi, nullptr, &s.pool));
    std::vector<VkDescriptorSetLayout> layouts = {r.pipelines->frameLayout, r.pipelines->drawLayout,
                                                  r.pipelines->lightsLayout};
    layouts.insert(layouts.end(), materials, r.pipelines->materialLayout);
    std::vector<VkDescriptorSet> sets(layouts.size());
    const VkDescriptorSetAllocateInfo ai{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
                                         .descriptorPool = s.pool,
                                         .descriptorSetCount = std::uint32_t(layouts.size()),
                                         .pSetLayouts = layouts.data()};
    VK_CHECK(vkAllocateDescriptorSets(r.device->handle(), &ai, sets.data()));
    s.frame = sets[0], s.draw = sets[1], s.lights = sets[2];
    s.materials.assign(sets.begin() + 3, sets.end());
}

// Material m's set: its textures (white where absent or unused), the shadow map and its
// uniforms. Returns the bits (TEX_*) of the slots that have a decoded texture.
int writeMaterialSet(RenderDevice& r, SceneSets& s, const scene::Material& material, std::uint32_t m, bool used,
                     const Attachment& shadowMap, DescriptorWrites& w, std::vector<std::string>& warnings) {
    const GpuTexture white = r.textures->white();
    const auto refs = materialTextureRefs(material);
    int present = 0;
    for (int slot = 0; slot < RENDER_TEXTURE_COUNT; ++slot) {
        const GpuTexture* t = used ? r.textures->get(*refs[slot], warnings) : nullptr;
        if (t) present |= 1 << slot;
        w.image(s.materials[m], slot, t ? t->texture->view() : white.texture->view(), t ? t->sampler : white.sampler);
    }
    const gl::MaterialUniforms mu = materialUniforms(material, present);
    std::memcpy(static_cast<std::uint8_t*>(s.materialUbo->mapped()) + m * s.materialStride, &mu, sizeof(mu));
    w.image(s.materials[m], BINDING_SHADOW_MAP, shadowMap.view, r.shadowSampler);
    w.buffer(s.materials[m], BINDING_MATERIAL, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, s.materialUbo->handle(),
             m * s.materialStride, sizeof(gl::MaterialUniforms));
    return present;
}

}  // namespace

SceneSets::~SceneSets() {
    if (pool) vkDestroyDescriptorPool(device->handle(), pool, nullptr);
}

std::unique_ptr<SceneSets> createSceneSets(RenderDevice& r, const MaterialTable& table, std::vector<Draw>& draws,
                                           const Attachment& shadowMap, std::vector<std::string>& warnings) {
    auto s = std::make_unique<SceneSets>();
    s->device = r.device;
    const std::uint32_t materials = std::uint32_t(table.materials.size());
    createUniformBuffers(r, *s, draws.size(), materials);
    allocateSets(r, *s, materials);

    DescriptorWrites w;
    w.buffer(s->frame, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, s->frameUbo->handle(), 0, sizeof(gl::FrameUniforms));
    w.buffer(s->draw, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, s->drawUbo->handle(), 0, sizeof(gl::DrawUniforms));
    w.buffer(s->lights, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, s->lightsUbo->handle(), 0, sizeof(gl::LightUniforms));
    for (std::uint32_t m = 0; m < materials; ++m) {
        const bool used = std::any_of(draws.begin(), draws.end(), [&](const Draw& d) { return d.material == int(m); });
        const int present = writeMaterialSet(r, *s, table.materials[m], m, used, shadowMap, w, warnings);
        for (Draw& d : draws)
            if (d.material == int(m)) d.features = drawFeatures(d.vertexColors, present);
    }
    w.apply(r.device->handle());
    bindEnvironment(r, *s, nullptr);
    return s;
}

void bindEnvironment(const RenderDevice& r, SceneSets& s, const EnvironmentPtr& env) {
    if (s.environmentWritten && env == s.environment) return;
    const VkImageView cube = env ? env->env_cube->view() : r.blackCube->view();
    const VkImageView irradiance = env ? env->irradiance->view() : r.blackCube->view();
    const VkImageView prefiltered = env ? env->prefiltered->view() : r.blackCube->view();
    const VkImageView lut = env ? env->brdf_lut->view() : r.textures->white().texture->view();
    DescriptorWrites w;
    for (VkDescriptorSet set : s.materials) {
        w.image(set, BINDING_ENV_CUBE, cube, r.iblSampler);
        w.image(set, BINDING_IRRADIANCE, irradiance, r.iblSampler);
        w.image(set, BINDING_PREFILTERED, prefiltered, r.iblSampler);
        w.image(set, BINDING_BRDF_LUT, lut, r.lutSampler);
    }
    w.apply(r.device->handle());
    s.environment = env;
    s.environmentWritten = true;
}

}  // namespace heliograph::render
