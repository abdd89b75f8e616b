#include "stages/render/turntable.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <optional>

#include "pipeline/core/error.h"
#include "pipeline/gpu/buffer.h"
#include "pipeline/gpu/compute.h"
#include "pipeline/gpu/gpu_timer.h"
#include "pipeline/gpu/vk_check.h"
#include "shaders/render/render_interface.h"
#include "stages/render/attachments.h"
#include "stages/render/frame_data.h"
#include "stages/render/gpu_scene.h"
#include "stages/render/shadow_casters.h"
#include "stages/render/pipelines.h"
#include "stages/render/tonemap.h"
#include "stages/render/view_setup.h"
#include "stages/render/visibility_pass.h"
#include "stages/subdivide/refine.h"

namespace heliograph::render {

namespace gl = gpu_layout;
static_assert(sizeof(gl::FrameUniforms) % 16 == 0 && sizeof(gl::DrawUniforms) % 16 == 0 &&
              sizeof(gl::MaterialUniforms) % 16 == 0 && sizeof(gl::LightUniforms) % 16 == 0);

namespace {

struct Draw {
    int mesh = -1;
    std::uint32_t range = 0;
    int material = 0;  // index into the material slots (the default material is the last)
    glm::dmat4 world{1.0};
    float vertexColorMode = 0.0f;  // DrawUniforms::flags.x
    bool doubleSided = false;
    bool blended = false;
    bool masked = false;         // alpha mask: the shadow pass tests the cutout too
    int features = FEATURE_ALL;  // the attributes its pipeline reads (FEATURE_* bits)
    std::uint64_t firstTriangle = 0;  // visibility buffer id of its first triangle
};

VkDeviceSize alignUp(VkDeviceSize v, VkDeviceSize a) { return (v + a - 1) / a * a; }

bool isGltf(const std::string& path) {
    auto dot = path.rfind('.');
    std::string ext = dot == std::string::npos ? "" : path.substr(dot);
    for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".gltf" || ext == ".glb";
}

VkSampleCountFlagBits sampleBits(std::uint32_t n) {
    return n >= 8   ? VK_SAMPLE_COUNT_8_BIT
           : n >= 4 ? VK_SAMPLE_COUNT_4_BIT
           : n >= 2 ? VK_SAMPLE_COUNT_2_BIT
                    : VK_SAMPLE_COUNT_1_BIT;
}

}  // namespace

struct TurntableRenderer::Impl {
    std::shared_ptr<const gpu::Device> device;
    std::shared_ptr<gpu::TexturePool> pool;
    std::unique_ptr<RenderPipelines> pipelines;
    std::unique_ptr<TextureCache> textures;
    std::vector<std::string> warnings;

    // Scene state kept from setScene (meshes themselves only live on the GPU).
    scene::UpAxis upAxis = scene::UpAxis::Y;
    std::vector<scene::Camera> cameras;
    std::vector<scene::Light> lights;
    std::string sourcePath;
    SceneSphere sphere;
    std::map<int, GpuMesh> meshes;
    std::map<int, GpuMesh> shadowCasters;  // coarser stand-ins in the shadow pass (shadow_casters.h)
    std::vector<Draw> draws;
    std::size_t materialCount = 0;  // scene materials + 1 default

    VkDescriptorPool descriptorPool = VK_NULL_HANDLE;
    VkDescriptorSet frameSet = VK_NULL_HANDLE, drawSet = VK_NULL_HANDLE, lightsSet = VK_NULL_HANDLE;
    std::vector<VkDescriptorSet> materialSets;
    std::unique_ptr<gpu::Buffer> frameUbo, lightsUbo, drawUbo, materialUbo;
    VkDeviceSize drawStride = 0, materialStride = 0;

    std::uint32_t targetWidth = 0, targetHeight = 0;
    VkSampleCountFlagBits targetSamples = VK_SAMPLE_COUNT_1_BIT;
    std::unique_ptr<Attachment> msaaColor, depth, resolved, shadowMap;
    std::unique_ptr<gpu::Buffer> readback;  // the linear target, only for frames that keep it
    // The display transform runs on the GPU: frames come back as RGBA8 (a quarter of the bytes)
    // with no per-pixel CPU work (tonemap.cpp's displayEncode is the reference it is tested on).
    std::unique_ptr<gpu::ComputePipeline> display;
    std::unique_ptr<gpu::Buffer> srgbTable, displayBuffer;
    VkDescriptorSet displaySet = VK_NULL_HANDLE;

    VkSampler shadowSampler = VK_NULL_HANDLE, iblSampler = VK_NULL_HANDLE, lutSampler = VK_NULL_HANDLE;
    std::shared_ptr<const gpu::Texture> dummyCube;
    EnvironmentPtr boundEnv;  // keep-alive with the consumer: the sets point at its textures
    bool envWritten = false;
    std::unique_ptr<gpu::GpuTimer> timer;
    std::unique_ptr<VisibilityPass> visibility;  // the main pass's visibility-buffer path
    bool visibilityBound = false;                // its set matches the current targets and scene
    std::string forwardReason;                   // why the scene must shade forward ("" if it need not)
    std::string mainPass;                        // the last frame's: "visibility" or "forward (why)"
    // The frame being recorded: eye and object spin for the back-face cluster test, which needs a
    // perspective camera (an orthographic one keeps every cluster).
    glm::dvec3 frameEye{0.0};
    glm::dmat4 frameObjectSpin{1.0};
    bool cullBackClusters = false;
    // What the shadow map holds: re-rendering it is skipped while light and object stay put
    // (camera and environment spins), which halves the geometry work per frame on lavapipe.
    std::optional<std::pair<glm::dmat4, glm::dmat4>> shadowContents;

    Impl(std::shared_ptr<const gpu::Device> d, std::shared_ptr<gpu::TexturePool> p)
        : device(std::move(d)), pool(std::move(p)) {
        pipelines = std::make_unique<RenderPipelines>(device);
        textures = std::make_unique<TextureCache>(device, pool);
        timer = std::make_unique<gpu::GpuTimer>(device, 4);
        VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
        si.magFilter = si.minFilter = VK_FILTER_LINEAR;
        si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
        si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
        si.maxLod = VK_LOD_CLAMP_NONE;
        VK_CHECK(vkCreateSampler(device->handle(), &si, nullptr, &iblSampler));
        si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
        si.maxLod = 0.0f;
        VK_CHECK(vkCreateSampler(device->handle(), &si, nullptr, &lutSampler));
        // Comparison sampler: each tap returns the bilinear-filtered fraction of lit texels.
        si.compareEnable = VK_TRUE;
        si.compareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
        si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
        si.borderColor = VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE;
        VkFormatProperties fp;
        vkGetPhysicalDeviceFormatProperties(device->physical(), kDepthFormat, &fp);
        if (!(fp.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT))
            si.magFilter = si.minFilter = VK_FILTER_NEAREST;
        VK_CHECK(vkCreateSampler(device->handle(), &si, nullptr, &shadowSampler));

        display = std::make_unique<gpu::ComputePipeline>(
            device, "render/display_encode.comp",
            std::vector<VkDescriptorType>{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                          VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER},
            sizeof(gl::DisplayPush));
        srgbTable = std::make_unique<gpu::Buffer>(device, 64 * sizeof(glm::vec4), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
        std::memset(srgbTable->mapped(), 0, 64 * sizeof(glm::vec4));
        std::memcpy(srgbTable->mapped(), srgbMidpoints().data(), sizeof(float) * srgbMidpoints().size());
        dummyCube = pool->allocCubemap(1, VK_FORMAT_R32G32B32A32_SFLOAT, 1,
                                       VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT);
        device->submitAndWait([&](VkCommandBuffer cmd) {
            gpu::imageBarrier(cmd, *dummyCube, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
            VkClearColorValue zero{};
            VkImageSubresourceRange r{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 6};
            vkCmdClearColorImage(cmd, dummyCube->image(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &zero, 1, &r);
            gpu::imageBarrier(cmd, *dummyCube, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                              VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        });
    }

    ~Impl() {
        VkDevice d = device->handle();
        if (descriptorPool) vkDestroyDescriptorPool(d, descriptorPool, nullptr);
        for (VkSampler s : {shadowSampler, iblSampler, lutSampler}) vkDestroySampler(d, s, nullptr);
    }

    std::uint32_t supportedSamples(std::uint32_t requested) const {
        VkImageFormatProperties cp{}, dp{};
        VK_CHECK(vkGetPhysicalDeviceImageFormatProperties(device->physical(), kColorFormat, VK_IMAGE_TYPE_2D,
                                                          VK_IMAGE_TILING_OPTIMAL, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                                                          0, &cp));
        VK_CHECK(vkGetPhysicalDeviceImageFormatProperties(device->physical(), kDepthFormat, VK_IMAGE_TYPE_2D,
                                                          VK_IMAGE_TILING_OPTIMAL,
                                                          VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, 0, &dp));
        VkSampleCountFlags ok = cp.sampleCounts & dp.sampleCounts &
                                device->properties().limits.framebufferColorSampleCounts &
                                device->properties().limits.framebufferDepthSampleCounts;
        for (std::uint32_t n = std::max(1u, requested); n > 1; n /= 2)
            if (ok & sampleBits(n)) return n;
        return 1;
    }

    void setScene(const scene::Scene& scene, const RenderSettings& settings);
    void writeEnvironment(const EnvironmentPtr& env);
    void ensureTargets(const RenderSettings& settings);
    RenderedFrame render(std::uint32_t index, const RenderSettings& settings, const EnvironmentPtr& env,
                         bool keepLinear);
    void recordShadowPass(VkCommandBuffer cmd, const glm::dmat4& lightViewProj, const glm::dmat4& objectSpin);
    void recordMainPass(VkCommandBuffer cmd, const RenderSettings& settings, bool drawBackground,
                        const glm::vec4& clear, const std::vector<std::size_t>& order);
    void recordVisibilityPass(VkCommandBuffer cmd, const RenderSettings& settings, const std::vector<std::size_t>& order);
    void recordDraw(VkCommandBuffer cmd, std::size_t drawIndex, bool attributes);
    void beginMainRendering(VkCommandBuffer cmd, const RenderSettings& settings, const VkRenderingAttachmentInfo& color);
    std::vector<VisibilityPass::MaterialRegion> materialRegions(const glm::dmat4& viewProj, const glm::dmat4& objectSpin,
                                                                const RenderSettings& settings) const;
    static bool mirrored(const Draw& d) { return glm::determinant(glm::dmat3(d.world)) < 0.0; }
};

// ---------------------------------------------------------------------------------------------
// setScene: refine, upload, decode textures, build descriptor sets.

void TurntableRenderer::Impl::setScene(const scene::Scene& scene, const RenderSettings& settings) {
    if (descriptorPool) {
        vkDestroyDescriptorPool(device->handle(), descriptorPool, nullptr);
        descriptorPool = VK_NULL_HANDLE;
    }
    meshes.clear();
    shadowCasters.clear();
    draws.clear();
    materialSets.clear();
    warnings.clear();
    boundEnv.reset();
    envWritten = false;
    shadowContents.reset();
    upAxis = scene.upAxis;
    cameras = scene.cameras;
    lights = scene.lights;
    sourcePath = scene.sourcePath;
    sphere = sceneSphere(scene);
    chooseCamera(scene, settings, sphere);  // InputError now for a bad --camera, not at frame 0

    // Materials: the scene's, then the default one (used by ranges with no binding).
    std::vector<scene::Material> materials = scene.materials;
    materials.push_back(scene::Material{});
    materialCount = materials.size();
    const int defaultMaterial = static_cast<int>(materials.size() - 1);
    auto resolve = [&](int rangeMaterial, int instanceOverride) {
        int m = rangeMaterial >= 0 ? rangeMaterial : instanceOverride;
        return m >= 0 && m < defaultMaterial ? m : defaultMaterial;
    };

    // Which meshes are drawn, and whether any of their materials has a normal map.
    std::map<int, bool> wantTangents;
    for (const auto& inst : scene.instances) {
        if (inst.mesh < 0 || inst.mesh >= int(scene.meshes.size())) continue;
        const scene::Mesh& mesh = scene.meshes[inst.mesh];
        bool normalMap = false;
        auto check = [&](int rangeMaterial) {
            normalMap |= materials[resolve(rangeMaterial, inst.materialOverride)].normalTexture.valid();
        };
        check(mesh.material);
        for (const auto& s : mesh.subsets) check(s.material >= 0 ? s.material : mesh.material);
        wantTangents[inst.mesh] = wantTangents[inst.mesh] || normalMap;
    }
    // Shadow map: cleared to the far plane so an unused map reads "lit".
    const std::uint32_t shadowSize = settings.shadowMapSize
                                         ? settings.shadowMapSize
                                         : std::clamp(2 * std::max(settings.width, settings.height), 512u, 2048u);
    // Whether any light casts a shadow (the key light's direction does not change that).
    const LightSetup lightCheck = buildLights(lights, settings, glm::dvec3(0, 1, 0));
    // Shadow casters may be coarser than the render (shadow_casters.h): within a quarter texel,
    // in each mesh's own units at the largest scale any instance gives it.
    std::map<int, double> casterTolerance;
    for (const auto& inst : scene.instances) {
        const glm::dmat3 m(inst.worldTransform);
        const double scale = std::max({glm::length(m[0]), glm::length(m[1]), glm::length(m[2]), 1e-300});
        const double t = kShadowCasterTexels * shadowTexelWorld(sphere.radius, shadowSize) / scale;
        auto [it, fresh] = casterTolerance.emplace(inst.mesh, t);
        if (!fresh) it->second = std::min(it->second, t);
    }
    // Every drawn mesh in one set of buffers, readable by the visibility buffer's shading.
    std::vector<int> refinedIndex;
    std::vector<scene::TriangleMesh> refined;
    for (const auto& [index, tangents] : wantTangents) {
        subdivide::RefineOptions opts;
        opts.wantTangents = tangents;
        opts.source = scene.sourcePath;
        opts.warnings = &warnings;
        scene::TriangleMesh tri = subdivide::refineMesh(scene.meshes[index], settings.complexity, opts);
        if (tangents && tri.tangents.empty() && !tri.uvs.empty()) subdivide::computeTangents(tri);
        if (tri.indices.empty()) continue;
        const std::size_t ranges = tri.ranges.size();
        refinedIndex.push_back(index);
        refined.push_back(std::move(tri));
        if (!settings.coarseShadowCasters || !lightCheck.shadowedDirection) continue;
        auto caster = coarserShadowCaster(scene.meshes[index], settings.complexity, casterTolerance.at(index), opts);
        if (caster && caster->ranges.size() == ranges) shadowCasters.emplace(index, uploadMesh(device, std::move(*caster)));
    }
    std::vector<GpuMesh> uploaded = uploadMeshes(device, std::move(refined), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    for (std::size_t k = 0; k < uploaded.size(); ++k) meshes.emplace(refinedIndex[k], std::move(uploaded[k]));

    const bool gltf = isGltf(scene.sourcePath);
    for (const auto& inst : scene.instances) {
        auto it = meshes.find(inst.mesh);
        if (it == meshes.end()) continue;
        const GpuMesh& gm = it->second;
        for (std::uint32_t r = 0; r < gm.ranges.size(); ++r) {
            if (gm.ranges[r].material == -2 || gm.ranges[r].indexCount == 0) continue;  // holes
            Draw d;
            d.mesh = inst.mesh;
            d.range = r;
            d.material = resolve(gm.ranges[r].material, inst.materialOverride);
            d.world = inst.worldTransform;
            const bool bound = d.material != defaultMaterial;
            d.vertexColorMode =
                !gm.hasColors ? 0.0f : !bound ? 2.0f : gltf || materials[d.material].vertexColor ? 1.0f : 0.0f;
            d.doubleSided = gm.doubleSided || materials[d.material].doubleSided;
            d.blended = materials[d.material].alphaMode == scene::AlphaMode::Blend;
            d.masked = materials[d.material].alphaMode == scene::AlphaMode::Mask;
            draws.push_back(d);
        }
    }

    for (auto& w : lightCheck.warnings) warnings.push_back(w);

    // Visibility ids: each draw's triangles numbered on from the previous draw's.
    std::uint64_t triangles = 0;
    for (Draw& d : draws) {
        d.firstTriangle = triangles;
        triangles += meshes.at(d.mesh).ranges[d.range].indexCount / 3;
    }
    forwardReason.clear();
    if (!settings.visibilityBuffer)
        forwardReason = "the visibility buffer is off";
    else if (std::any_of(draws.begin(), draws.end(), [](const Draw& d) { return d.blended; }))
        forwardReason = "the scene has alpha-blended materials";
    else if (triangles > VIS_MAX_TRIANGLES)
        forwardReason = fmt::format("{} triangles exceed the visibility buffer's {}", triangles, VIS_MAX_TRIANGLES);
    visibilityBound = false;

    // Uniform buffers.
    const VkDeviceSize align = device->properties().limits.minUniformBufferOffsetAlignment;
    drawStride = alignUp(sizeof(gl::DrawUniforms), align);
    materialStride = alignUp(sizeof(gl::MaterialUniforms), align);
    frameUbo = std::make_unique<gpu::Buffer>(device, sizeof(gl::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
    lightsUbo = std::make_unique<gpu::Buffer>(device, sizeof(gl::LightUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
    drawUbo = std::make_unique<gpu::Buffer>(device, drawStride * std::max<std::size_t>(1, draws.size()),
                                            VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    materialUbo =
        std::make_unique<gpu::Buffer>(device, materialStride * materialCount, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);

    shadowMap = std::make_unique<Attachment>(
        device, shadowSize, shadowSize, kDepthFormat, VK_SAMPLE_COUNT_1_BIT,
        VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT);
    device->submitAndWait([&](VkCommandBuffer cmd) {
        transition(cmd, shadowMap->image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
        VkClearDepthStencilValue far{1.0f, 0};
        VkImageSubresourceRange r{VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
        vkCmdClearDepthStencilImage(cmd, shadowMap->image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &far, 1, &r);
        transition(cmd, shadowMap->image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    });

    // Descriptor sets: 3 shared, one material set per material.
    const std::uint32_t nMat = static_cast<std::uint32_t>(materialCount);
    std::array<VkDescriptorPoolSize, 3> sizes = {
        VkDescriptorPoolSize{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 2 + nMat},
        VkDescriptorPoolSize{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1},
        VkDescriptorPoolSize{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, nMat * (BINDING_BRDF_LUT + 1)}};
    VkDescriptorPoolCreateInfo pi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pi.maxSets = 3 + nMat;
    pi.poolSizeCount = static_cast<std::uint32_t>(sizes.size());
    pi.pPoolSizes = sizes.data();
    VK_CHECK(vkCreateDescriptorPool(device->handle(), &pi, nullptr, &descriptorPool));
    std::vector<VkDescriptorSetLayout> layouts = {pipelines->frameLayout, pipelines->drawLayout,
                                                  pipelines->lightsLayout};
    layouts.insert(layouts.end(), nMat, pipelines->materialLayout);
    std::vector<VkDescriptorSet> sets(layouts.size());
    VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    ai.descriptorPool = descriptorPool;
    ai.descriptorSetCount = static_cast<std::uint32_t>(layouts.size());
    ai.pSetLayouts = layouts.data();
    VK_CHECK(vkAllocateDescriptorSets(device->handle(), &ai, sets.data()));
    frameSet = sets[0], drawSet = sets[1], lightsSet = sets[2];
    materialSets.assign(sets.begin() + 3, sets.end());

    std::vector<VkDescriptorBufferInfo> bufferInfos;
    bufferInfos.reserve(3 + nMat);
    std::vector<VkDescriptorImageInfo> imageInfos;
    imageInfos.reserve(nMat * 7);
    std::vector<VkWriteDescriptorSet> writes;
    auto writeBuffer = [&](VkDescriptorSet set, std::uint32_t binding, VkDescriptorType type, VkBuffer b,
                           VkDeviceSize offset, VkDeviceSize range) {
        bufferInfos.push_back({b, offset, range});
        VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w.dstSet = set, w.dstBinding = binding, w.descriptorCount = 1, w.descriptorType = type;
        w.pBufferInfo = &bufferInfos.back();
        writes.push_back(w);
    };
    auto writeImage = [&](VkDescriptorSet set, std::uint32_t binding, VkImageView view, VkSampler sampler) {
        imageInfos.push_back({sampler, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
        VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w.dstSet = set, w.dstBinding = binding, w.descriptorCount = 1;
        w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        w.pImageInfo = &imageInfos.back();
        writes.push_back(w);
    };
    writeBuffer(frameSet, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, frameUbo->handle(), 0, sizeof(gl::FrameUniforms));
    writeBuffer(drawSet, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, drawUbo->handle(), 0, sizeof(gl::DrawUniforms));
    writeBuffer(lightsSet, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, lightsUbo->handle(), 0, sizeof(gl::LightUniforms));
    GpuTexture white = textures->white();
    for (std::uint32_t m = 0; m < nMat; ++m) {
        const bool used = std::any_of(draws.begin(), draws.end(), [&](const Draw& d) { return d.material == int(m); });
        auto refs = materialTextureRefs(materials[m]);
        int present = 0;
        for (int slot = 0; slot < RENDER_TEXTURE_COUNT; ++slot) {
            const GpuTexture* t = used ? textures->get(*refs[slot], warnings) : nullptr;
            if (t) present |= 1 << slot;
            writeImage(materialSets[m], slot, t ? t->texture->view() : white.texture->view(),
                       t ? t->sampler : white.sampler);
        }
        for (Draw& d : draws)
            if (d.material == int(m))
                d.features = (present ? FEATURE_UV : 0) | (present & (1 << TEX_NORMAL) ? FEATURE_TANGENT : 0) |
                             (d.vertexColorMode > 0.0f ? FEATURE_COLOR : 0);
        gl::MaterialUniforms mu = materialUniforms(materials[m], present);
        std::memcpy(static_cast<std::uint8_t*>(materialUbo->mapped()) + m * materialStride, &mu, sizeof(mu));
        writeImage(materialSets[m], BINDING_SHADOW_MAP, shadowMap->view, shadowSampler);
        writeBuffer(materialSets[m], BINDING_MATERIAL, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, materialUbo->handle(),
                    m * materialStride, sizeof(gl::MaterialUniforms));
    }
    vkUpdateDescriptorSets(device->handle(), static_cast<std::uint32_t>(writes.size()), writes.data(), 0, nullptr);
    writeEnvironment(nullptr);
}

void TurntableRenderer::Impl::writeEnvironment(const EnvironmentPtr& env) {
    if (envWritten && env == boundEnv) return;
    VkImageView cube = env ? env->env_cube->view() : dummyCube->view();
    VkImageView irr = env ? env->irradiance->view() : dummyCube->view();
    VkImageView pre = env ? env->prefiltered->view() : dummyCube->view();
    VkImageView lut = env ? env->brdf_lut->view() : textures->white().texture->view();
    std::vector<VkDescriptorImageInfo> infos;
    infos.reserve(materialSets.size() * 4);
    std::vector<VkWriteDescriptorSet> writes;
    for (VkDescriptorSet set : materialSets) {
        std::pair<std::uint32_t, VkImageView> bindings[] = {
            {BINDING_ENV_CUBE, cube}, {BINDING_IRRADIANCE, irr}, {BINDING_PREFILTERED, pre}, {BINDING_BRDF_LUT, lut}};
        for (auto [b, view] : bindings) {
            infos.push_back(
                {b == BINDING_BRDF_LUT ? lutSampler : iblSampler, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
            VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
            w.dstSet = set, w.dstBinding = b, w.descriptorCount = 1;
            w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
            w.pImageInfo = &infos.back();
            writes.push_back(w);
        }
    }
    vkUpdateDescriptorSets(device->handle(), static_cast<std::uint32_t>(writes.size()), writes.data(), 0, nullptr);
    boundEnv = env;
    envWritten = true;
}

void TurntableRenderer::Impl::ensureTargets(const RenderSettings& s) {
    VkSampleCountFlagBits samples = sampleBits(supportedSamples(s.msaa));
    pipelines->ensureSamples(samples);
    std::string unsupported = VisibilityPass::unsupportedReason(*device, samples);
    const std::string& why = !forwardReason.empty() ? forwardReason : unsupported;
    mainPass = why.empty() ? "visibility" : "forward (" + why + ")";
    const bool forward = !why.empty();
    if (resolved && targetWidth == s.width && targetHeight == s.height && targetSamples == samples &&
        (msaaColor != nullptr) == (forward && samples != VK_SAMPLE_COUNT_1_BIT))
        return;
    msaaColor.reset();
    depth.reset();
    resolved.reset();
    visibilityBound = false;
    targetWidth = s.width, targetHeight = s.height, targetSamples = samples;
    resolved = std::make_unique<Attachment>(
        device, s.width, s.height, kColorFormat, VK_SAMPLE_COUNT_1_BIT,
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_STORAGE_BIT);
    if (forward && samples != VK_SAMPLE_COUNT_1_BIT)  // the visibility path shades into `resolved`
        msaaColor =
            std::make_unique<Attachment>(device, s.width, s.height, kColorFormat, samples,
                                         VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT);
    depth = std::make_unique<Attachment>(device, s.width, s.height, kDepthFormat, samples,
                                         VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);

    readback =
        std::make_unique<gpu::Buffer>(device, VkDeviceSize(s.width) * s.height * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    displayBuffer =
        std::make_unique<gpu::Buffer>(device, VkDeviceSize(s.width) * s.height * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    display->resetSets();
    gpu::DescriptorWrite table{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER};
    table.buffer = srgbTable->handle();
    displaySet = display->makeSet({gpu::DescriptorWrite::storageImage(resolved->view),
                                   gpu::DescriptorWrite::storageBuffer(displayBuffer->handle()), table});
}

// ---------------------------------------------------------------------------------------------
// Frames.

void TurntableRenderer::Impl::recordShadowPass(VkCommandBuffer cmd, const glm::dmat4& lightViewProj,
                                               const glm::dmat4& objectSpin) {
    transition(cmd, shadowMap->image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
               VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
    VkRenderingAttachmentInfo da{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    da.imageView = shadowMap->view;
    da.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    da.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    da.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    da.clearValue.depthStencil = {1.0f, 0};
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = {{0, 0}, {shadowMap->width, shadowMap->height}};
    ri.layerCount = 1;
    ri.pDepthAttachment = &da;
    vkCmdBeginRendering(cmd, &ri);
    VkViewport vp{0, 0, float(shadowMap->width), float(shadowMap->height), 0.0f, 1.0f};
    VkRect2D sc{{0, 0}, {shadowMap->width, shadowMap->height}};
    vkCmdSetViewport(cmd, 0, 1, &vp);
    vkCmdSetScissor(cmd, 0, 1, &sc);
    VkPipeline current = VK_NULL_HANDLE;
    for (const Draw& d : draws) {
        if (d.blended) continue;  // blended surfaces let light through (no coverage in the map)
        auto caster = shadowCasters.find(d.mesh);
        const GpuMesh& gm = caster != shadowCasters.end() ? caster->second : meshes.at(d.mesh);
        // Masked materials cut their shadow out where the PBR pass cuts the surface out.
        VkPipeline p = d.masked ? pipelines->shadowMasked : pipelines->shadow;
        VkPipelineLayout layout = d.masked ? pipelines->shadowMaskedLayout : pipelines->shadowLayout;
        if (p != current) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, current = p);
        if (d.masked)
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &materialSets[d.material], 0,
                                    nullptr);
        gl::ShadowPush push{glm::mat4(lightViewProj * objectSpin * d.world)};
        vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), &push);
        VkDeviceSize zeros[2] = {0, 0};
        VkBuffer vbs[2] = {gm.positions->handle(), gm.attributes->handle()};
        vkCmdBindVertexBuffers(cmd, 0, d.masked ? 2 : 1, vbs, zeros);
        vkCmdBindIndexBuffer(cmd, gm.indices->handle(), 0, VK_INDEX_TYPE_UINT32);
        const auto& r = gm.ranges[d.range];
        vkCmdDrawIndexed(cmd, r.indexCount, 1, gm.indexBase + r.firstIndex, std::int32_t(gm.vertexBase), 0);
    }
    vkCmdEndRendering(cmd);
    transition(cmd, shadowMap->image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
               VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
}

void TurntableRenderer::Impl::recordMainPass(VkCommandBuffer cmd, const RenderSettings& s, bool drawBackground,
                                             const glm::vec4& clear, const std::vector<std::size_t>& order) {
    const bool msaa = msaaColor != nullptr;
    if (msaa)
        transition(cmd, msaaColor->image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    transition(cmd, resolved->image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
               VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    transition(cmd, depth->image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
               VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
    VkRenderingAttachmentInfo ca{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    ca.imageView = msaa ? msaaColor->view : resolved->view;
    ca.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    ca.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    ca.storeOp = msaa ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
    ca.clearValue.color = {{clear.r, clear.g, clear.b, clear.a}};
    if (msaa) {
        ca.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
        ca.resolveImageView = resolved->view;
        ca.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    }
    beginMainRendering(cmd, s, ca);
    VkPipelineLayout layout = pipelines->pbrLayout;
    if (drawBackground) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines->background);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 3, 1, &materialSets.back(), 0, nullptr);
        vkCmdDraw(cmd, 3, 1, 0, 0);
    }
    VkPipeline current = VK_NULL_HANDLE;
    for (std::size_t i : order) {
        const Draw& d = draws[i];
        VkPipeline p = pipelines->color(d.blended, d.features);
        if (p != current) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, current = p);
        recordDraw(cmd, i, true);
    }
    vkCmdEndRendering(cmd);
}

// One draw of the main pass (forward or visibility) with the PBR layout's sets 0-2 bound: its
// faces, draw slot, material set and mesh; `attributes` false binds positions only.
void TurntableRenderer::Impl::recordDraw(VkCommandBuffer cmd, std::size_t i, bool attributes) {
    const Draw& d = draws[i];
    VkPipelineLayout layout = pipelines->pbrLayout;
    const GpuMesh& gm = meshes.at(d.mesh);
    vkCmdSetCullMode(cmd, d.doubleSided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT);
    // A mirroring transform reverses the winding of every triangle.
    vkCmdSetFrontFace(cmd, mirrored(d) ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE);
    std::uint32_t offset = static_cast<std::uint32_t>(i * drawStride);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 1, 1, &drawSet, 1, &offset);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 3, 1, &materialSets[d.material], 0, nullptr);
    VkBuffer vbs[2] = {gm.positions->handle(), gm.attributes->handle()};
    VkDeviceSize offs[2] = {0, 0};
    vkCmdBindVertexBuffers(cmd, 0, attributes ? 2 : 1, vbs, offs);
    vkCmdBindIndexBuffer(cmd, gm.indices->handle(), 0, VK_INDEX_TYPE_UINT32);
    const auto& r = gm.ranges[d.range];
    const std::uint32_t triangles = r.indexCount / 3;
    std::vector<TriangleRun> runs;
    if (cullBackClusters && !d.doubleSided) {
        const glm::dvec3 eye(glm::inverse(frameObjectSpin * d.world) * glm::dvec4(frameEye, 1.0));
        runs = visibleRuns(gm.clusters[d.range], triangles, eye);
    } else {
        runs.push_back({0, triangles});
    }
    for (const TriangleRun& run : runs) {
        gl::RunPush push{glm::ivec4(int(run.first), 0, 0, 0)};
        vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push), &push);
        vkCmdDrawIndexed(cmd, 3 * run.count, 1, gm.indexBase + r.firstIndex + 3 * run.first,
                         std::int32_t(gm.vertexBase), 0);
    }
}

// The visibility buffer's raster pass: per sample, the id of the triangle in front (0 where
// none is); the depth test is the forward pass's, masked draws cut out as it cuts them.
void TurntableRenderer::Impl::recordVisibilityPass(VkCommandBuffer cmd, const RenderSettings& s,
                                                   const std::vector<std::size_t>& order) {
    const Attachment& ids = visibility->ids();
    transition(cmd, ids.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
               VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    transition(cmd, depth->image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
               VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
    VkRenderingAttachmentInfo ca{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    ca.imageView = ids.view;
    ca.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    ca.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    ca.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    ca.clearValue.color = {{0.0f, 0.0f, 0.0f, 0.0f}};
    beginMainRendering(cmd, s, ca);
    VkPipeline current = VK_NULL_HANDLE;
    for (std::size_t i : order) {
        const Draw& d = draws[i];
        VkPipeline p = pipelines->visibility(d.masked, d.features);
        if (p != current) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, current = p);
        recordDraw(cmd, i, d.masked);
    }
    vkCmdEndRendering(cmd);
    transition(cmd, ids.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
               VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
}

// Rendering into `color` and the multisampled depth (cleared), the flipped viewport, and the
// PBR layout's shared sets 0-2 bound: the start of both main passes.
void TurntableRenderer::Impl::beginMainRendering(VkCommandBuffer cmd, const RenderSettings& s,
                                                 const VkRenderingAttachmentInfo& color) {
    VkRenderingAttachmentInfo da{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    da.imageView = depth->view;
    da.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    da.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    da.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    da.clearValue.depthStencil = {1.0f, 0};
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = {{0, 0}, {s.width, s.height}};
    ri.layerCount = 1;
    ri.colorAttachmentCount = 1;
    ri.pColorAttachments = &color;
    ri.pDepthAttachment = &da;
    vkCmdBeginRendering(cmd, &ri);
    // Negative height: GL-style projection, counter-clockwise front faces, row 0 at the top.
    VkViewport vp{0, float(s.height), float(s.width), -float(s.height), 0.0f, 1.0f};
    VkRect2D sc{{0, 0}, {s.width, s.height}};
    vkCmdSetViewport(cmd, 0, 1, &vp);
    vkCmdSetScissor(cmd, 0, 1, &sc);
    std::uint32_t zeroOffset = 0;
    VkDescriptorSet shared[3] = {frameSet, drawSet, lightsSet};
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines->pbrLayout, 0, 3, shared, 1, &zeroOffset);
}

RenderedFrame TurntableRenderer::Impl::render(std::uint32_t index, const RenderSettings& s, const EnvironmentPtr& env,
                                              bool keepLinear) {
    auto wallStart = std::chrono::steady_clock::now();
    if (!frameUbo) throw std::logic_error("TurntableRenderer::renderFrame before setScene");
    if (s.width == 0 || s.height == 0) throw InputError("--size", "the image size must be positive");
    ensureTargets(s);
    writeEnvironment(env);

    // The turntable: one angle, applied to whichever of camera, object or environment spins.
    const glm::dvec3 up = upVector(upAxis);
    const double degrees = turntableDegrees(index, s.frames);
    scene::Scene camScene;
    camScene.upAxis = upAxis;
    camScene.cameras = cameras;
    camScene.sourcePath = sourcePath;
    const BaseCamera base = chooseCamera(camScene, s, sphere);
    const double aspect = double(s.width) / double(s.height);
    const ViewSetup view = frameView(base, sphere, up, s.spin == RenderSettings::Spin::Camera ? degrees : 0.0, aspect);
    const glm::dmat4 objectSpin =
        s.spin == RenderSettings::Spin::Object ? spinAbout(up, sphere.center, degrees) : glm::dmat4(1.0);
    glm::dmat3 envToWorld = glm::dmat3(s.environmentRotation);
    if (s.spin == RenderSettings::Spin::Environment)
        envToWorld = glm::dmat3(spinAbout(up, glm::dvec3(0), degrees)) * envToWorld;

    frameEye = view.eye;
    frameObjectSpin = objectSpin;
    cullBackClusters = view.proj[2][3] == -1.0 && view.proj[3][3] == 0.0;

    LightSetup lightSetup = buildLights(lights, s, keyLightDirection(base, up));
    const bool shadowPass = lightSetup.shadowedDirection.has_value() && !draws.empty();
    const glm::dmat4 lightViewProj =
        shadowPass ? shadowViewProj(*lightSetup.shadowedDirection, sphere, up) : glm::dmat4(1.0);

    gl::FrameUniforms f{};
    const glm::dmat4 viewProj = view.proj * view.view;
    f.viewProj = glm::mat4(viewProj);
    f.invViewProj = glm::mat4(glm::inverse(viewProj));
    f.shadowViewProj = glm::mat4(lightViewProj);
    f.envFromWorld = glm::mat4(glm::mat3(glm::transpose(envToWorld)));
    f.cameraPos = glm::vec4(glm::vec3(view.eye), 1.0f);
    f.ambient = glm::vec4(s.ambient, 0.0f);
    f.envScale = glm::vec4(s.environmentTint * (env ? env->intensity : 1.0f), 0.0f);
    const int bgMode = s.background == RenderSettings::Background::Transparent     ? BACKGROUND_TRANSPARENT
                       : s.background == RenderSettings::Background::Color || !env ? BACKGROUND_COLOR
                                                                                   : BACKGROUND_ENVIRONMENT;
    f.ibl = glm::vec4(env ? 1.0f : 0.0f, env ? float(env->prefiltered_mip_count) : 1.0f, shadowPass ? 1.0f : 0.0f,
                      float(bgMode));
    const float texelWorld = float(shadowTexelWorld(sphere.radius, shadowMap->width));
    f.shadow = glm::vec4(1.0f / float(shadowMap->width), 0.0005f, 1.5f * texelWorld, 1.0f);
    f.backgroundColor = glm::vec4(s.backgroundColor, 1.0f);
    f.shading = glm::vec4(s.energyCompensation ? 1.0f : 0.0f, 0.0f, 0.0f, 0.0f);
    std::memcpy(frameUbo->mapped(), &f, sizeof(f));
    std::memcpy(lightsUbo->mapped(), &lightSetup.uniforms, sizeof(lightSetup.uniforms));

    // Per-draw data, and the order: opaque first, then blended surfaces far to near.
    std::vector<std::size_t> order;
    std::vector<std::pair<double, std::size_t>> blended;
    for (std::size_t i = 0; i < draws.size(); ++i) {
        const Draw& d = draws[i];
        glm::dmat4 model = objectSpin * d.world;
        gl::DrawUniforms du{};
        du.model = glm::mat4(model);
        du.normalMatrix = glm::mat4(glm::mat3(glm::transpose(glm::inverse(glm::dmat3(model)))));
        du.flags = glm::vec4(d.vertexColorMode, d.doubleSided ? 1.0f : 0.0f, mirrored(d) ? 1.0f : 0.0f, 0.0f);
        const GpuMesh& gm = meshes.at(d.mesh);
        du.ids = glm::ivec4(int(d.firstTriangle), int(gm.indexBase + gm.ranges[d.range].firstIndex), int(gm.vertexBase),
                            d.material);
        std::memcpy(static_cast<std::uint8_t*>(drawUbo->mapped()) + i * drawStride, &du, sizeof(du));
        if (!d.blended) {
            order.push_back(i);
        } else {
            glm::dvec3 c(model * glm::dvec4(meshes.at(d.mesh).center, 1.0));
            blended.push_back({-(view.view * glm::dvec4(c, 1.0)).z, i});
        }
    }
    std::stable_sort(blended.begin(), blended.end(), [](auto& a, auto& b) { return a.first > b.first; });
    for (auto& b : blended) order.push_back(b.second);

    glm::vec4 clear = bgMode == BACKGROUND_TRANSPARENT ? glm::vec4(0.0f)
                      : bgMode == BACKGROUND_COLOR     ? glm::vec4(s.backgroundColor, 1.0f)
                                                       : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    const bool useVisibility = mainPass == "visibility";
    if (useVisibility && !visibilityBound) {
        if (!visibility) visibility = std::make_unique<VisibilityPass>(device, *pipelines);
        const GpuMesh& any = meshes.begin()->second;  // every drawn mesh shares these buffers
        visibility->bind(*resolved, targetSamples, *drawUbo, *any.indices, *any.positions, *any.attributes);
        visibilityBound = true;
    }
    device->submitAndWait([&](VkCommandBuffer cmd) {
        timer->reset(cmd);
        timer->begin(cmd, "frame");
        if (shadowPass && shadowContents != std::make_pair(lightViewProj, objectSpin)) {
            recordShadowPass(cmd, lightViewProj, objectSpin);
            shadowContents = std::make_pair(lightViewProj, objectSpin);
        }
        if (useVisibility) {
            recordVisibilityPass(cmd, s, order);
            transition(cmd, resolved->image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                       VK_IMAGE_LAYOUT_GENERAL);
            visibility->recordShading(cmd, frameSet, lightsSet, materialSets, materialRegions(viewProj, objectSpin, s),
                                      std::uint32_t(draws.size()), drawStride);
        } else {
            recordMainPass(cmd, s, bgMode == BACKGROUND_ENVIRONMENT, clear, order);
            transition(cmd, resolved->image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                       VK_IMAGE_LAYOUT_GENERAL);
        }
        gl::DisplayPush dp{glm::ivec4(int(s.width), int(s.height), int(s.tonemap), 0),
                           glm::vec4(std::exp2(s.exposure), 0.0f, 0.0f, 0.0f)};
        display->bind(cmd, displaySet, &dp, sizeof(dp));
        display->dispatch2D(cmd, s.width, s.height, 1);
        if (keepLinear) {
            VkBufferImageCopy region{};
            region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            region.imageExtent = {s.width, s.height, 1};
            vkCmdCopyImageToBuffer(cmd, resolved->image, VK_IMAGE_LAYOUT_GENERAL, readback->handle(), 1, &region);
        }
        // The host reads both buffers after the fence.
        VkMemoryBarrier2 toHost{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
        toHost.srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
        toHost.srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT;
        toHost.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
        toHost.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
        VkDependencyInfo di{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        di.memoryBarrierCount = 1;
        di.pMemoryBarriers = &toHost;
        vkCmdPipelineBarrier2(cmd, &di);
        timer->end(cmd);
    });

    RenderedFrame out;
    out.index = index;
    out.width = s.width;
    out.height = s.height;
    const std::size_t pixels = std::size_t(s.width) * s.height;
    if (keepLinear) {
        const float* src = static_cast<const float*>(readback->mapped());
        out.linearRgba.assign(src, src + pixels * 4);
    }
    const auto* rgba8 = static_cast<const std::uint8_t*>(displayBuffer->mapped());
    out.srgba8.assign(rgba8, rgba8 + pixels * 4);
    for (const auto& [name, ms] : timer->results()) out.gpuMs += ms;
    out.wallMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wallStart).count();
    return out;
}

// The screen rectangle of each material's draws this frame: its shading dispatch covers only
// those pixels.
std::vector<VisibilityPass::MaterialRegion> TurntableRenderer::Impl::materialRegions(
    const glm::dmat4& viewProj, const glm::dmat4& objectSpin, const RenderSettings& s) const {
    std::vector<VisibilityPass::MaterialRegion> regions;
    for (const Draw& d : draws) {
        const GpuMesh& gm = meshes.at(d.mesh);
        PixelRect r = projectedRect(viewProj * objectSpin * d.world, gm.lo, gm.hi, s.width, s.height);
        auto it = std::find_if(regions.begin(), regions.end(), [&](auto& g) { return g.material == d.material; });
        if (it == regions.end()) {
            regions.push_back({d.material, d.features, r});
        } else {
            it->features |= d.features;
            it->rect = unite(it->rect, r);
        }
    }
    return regions;
}

// ---------------------------------------------------------------------------------------------

TurntableRenderer::TurntableRenderer(std::shared_ptr<const gpu::Device> device, std::shared_ptr<gpu::TexturePool> pool)
    : impl_(std::make_unique<Impl>(std::move(device), std::move(pool))) {}

TurntableRenderer::~TurntableRenderer() = default;

void TurntableRenderer::setScene(const scene::Scene& scene, const RenderSettings& settings) {
    impl_->setScene(scene, settings);
}

RenderedFrame TurntableRenderer::renderFrame(std::uint32_t index, const RenderSettings& settings,
                                             const EnvironmentPtr& env, bool keepLinear) {
    return impl_->render(index, settings, env, keepLinear);
}

const std::vector<std::string>& TurntableRenderer::warnings() const { return impl_->warnings; }

std::vector<std::uint32_t> TurntableRenderer::pipelineLayoutSetCounts() const {
    return impl_->pipelines->layoutSetCounts();
}

std::uint32_t TurntableRenderer::effectiveMsaa(std::uint32_t requested) const {
    return impl_->supportedSamples(requested);
}

const std::string& TurntableRenderer::mainPass() const { return impl_->mainPass; }

}  // namespace heliograph::render
