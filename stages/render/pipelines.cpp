#include "stages/render/pipelines.h"

#include <array>

#include "pipeline/gpu/vk_check.h"
#include "shaders/registry.h"
#include "shaders/render/render_interface.h"
#include "stages/render/gpu_scene.h"

namespace heliograph::render {

namespace {

VkDescriptorSetLayout makeSetLayout(VkDevice d, const std::vector<VkDescriptorSetLayoutBinding>& bindings) {
    VkDescriptorSetLayoutCreateInfo ci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    ci.bindingCount = static_cast<std::uint32_t>(bindings.size());
    ci.pBindings = bindings.data();
    VkDescriptorSetLayout l = VK_NULL_HANDLE;
    VK_CHECK(vkCreateDescriptorSetLayout(d, &ci, nullptr, &l));
    return l;
}

VkDescriptorSetLayoutBinding binding(std::uint32_t b, VkDescriptorType type, VkShaderStageFlags stages) {
    return {b, type, 1, stages, nullptr};
}

}  // namespace

RenderPipelines::RenderPipelines(std::shared_ptr<const gpu::Device> device) : device_(std::move(device)) {
    VkDevice d = device_->handle();
    // Frame, lights and material sets are shared with the visibility buffer's compute shading.
    const VkShaderStageFlags fc = VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;
    const VkShaderStageFlags vfc = VK_SHADER_STAGE_VERTEX_BIT | fc;
    frameLayout = makeSetLayout(d, {binding(0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, vfc)});
    drawLayout = makeSetLayout(
        d, {binding(0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT)});
    lightsLayout = makeSetLayout(d, {binding(0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, fc)});
    std::vector<VkDescriptorSetLayoutBinding> material;
    for (std::uint32_t b = 0; b <= BINDING_BRDF_LUT; ++b)
        material.push_back(binding(b, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fc));
    material.push_back(binding(BINDING_MATERIAL, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, fc));
    materialLayout = makeSetLayout(d, material);
    const VkShaderStageFlags cs = VK_SHADER_STAGE_COMPUTE_BIT;
    visibilityLayout = makeSetLayout(d, {binding(VIS_BINDING_IDS, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, cs),
                                         binding(VIS_BINDING_DRAWS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, cs),
                                         binding(VIS_BINDING_INDICES, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, cs),
                                         binding(VIS_BINDING_POSITIONS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, cs),
                                         binding(VIS_BINDING_ATTRIBUTES, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, cs),
                                         binding(VIS_BINDING_OUTPUT, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, cs)});

    std::array<VkDescriptorSetLayout, 4> sets = {frameLayout, drawLayout, lightsLayout, materialLayout};
    VkPipelineLayoutCreateInfo pl{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    pl.setLayoutCount = static_cast<std::uint32_t>(sets.size());
    pl.pSetLayouts = sets.data();
    // The first triangle of each draw call within its Draw (back-face cluster runs).
    VkPushConstantRange runPush{VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(gpu_layout::RunPush)};
    pl.pushConstantRangeCount = 1;
    pl.pPushConstantRanges = &runPush;
    VK_CHECK(vkCreatePipelineLayout(d, &pl, nullptr, &pbrLayout));
    setCounts_.push_back(pl.setLayoutCount);

    std::array<VkDescriptorSetLayout, 4> visSets = {frameLayout, visibilityLayout, lightsLayout, materialLayout};
    VkPushConstantRange visPush{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(gpu_layout::VisShadePush)};
    pl.pSetLayouts = visSets.data();
    pl.pushConstantRangeCount = 1;
    pl.pPushConstantRanges = &visPush;
    VK_CHECK(vkCreatePipelineLayout(d, &pl, nullptr, &visibilityShadeLayout));
    setCounts_.push_back(pl.setLayoutCount);

    VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(gpu_layout::ShadowPush)};
    VkPipelineLayoutCreateInfo sl{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    sl.pushConstantRangeCount = 1;
    sl.pPushConstantRanges = &push;
    VK_CHECK(vkCreatePipelineLayout(d, &sl, nullptr, &shadowLayout));
    setCounts_.push_back(sl.setLayoutCount);
    sl.setLayoutCount = 1;
    sl.pSetLayouts = &materialLayout;
    VK_CHECK(vkCreatePipelineLayout(d, &sl, nullptr, &shadowMaskedLayout));
    setCounts_.push_back(sl.setLayoutCount);

    pbrVert_ = module("render/pbr.vert");
    pbrFrag_ = module("render/pbr.frag");
    bgVert_ = module("render/background.vert");
    bgFrag_ = module("render/background.frag");
    shadowVert_ = module("render/shadow.vert");
    shadowMaskedVert_ = module("render/shadow_masked.vert");
    shadowMaskedFrag_ = module("render/shadow_masked.frag");
    visibilityVert_ = module("render/visibility.vert");
    visibilityFrag_ = module("render/visibility.frag");
    visibilityMaskedFrag_ = module("render/visibility_masked.frag");
    visibilityShadeMs_ = module("render/visibility_shade.comp");
    visibilityShade1x_ = module("render/visibility_shade_1x.comp");
    shadow = buildShadow(false);
    shadowMasked = buildShadow(true);
}

RenderPipelines::~RenderPipelines() {
    VkDevice d = device_->handle();
    destroyColorPipelines();
    vkDestroyPipeline(d, shadow, nullptr);
    vkDestroyPipeline(d, shadowMasked, nullptr);
    for (VkShaderModule m : modules_) vkDestroyShaderModule(d, m, nullptr);
    vkDestroyPipelineLayout(d, pbrLayout, nullptr);
    vkDestroyPipelineLayout(d, shadowLayout, nullptr);
    vkDestroyPipelineLayout(d, shadowMaskedLayout, nullptr);
    vkDestroyPipelineLayout(d, visibilityShadeLayout, nullptr);
    for (VkDescriptorSetLayout l : {frameLayout, drawLayout, lightsLayout, materialLayout, visibilityLayout})
        vkDestroyDescriptorSetLayout(d, l, nullptr);
}

VkShaderModule RenderPipelines::module(const char* name) {
    auto words = shaders::spirv(name);
    VkShaderModuleCreateInfo ci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    ci.codeSize = words.size_bytes();
    ci.pCode = words.data();
    VkShaderModule m = VK_NULL_HANDLE;
    VK_CHECK(vkCreateShaderModule(device_->handle(), &ci, nullptr, &m));
    modules_.push_back(m);
    return m;
}

void RenderPipelines::destroyColorPipelines() {
    VkDevice d = device_->handle();
    for (auto& [key, p] : color_) vkDestroyPipeline(d, p, nullptr);
    color_.clear();
    for (auto& [key, p] : visibility_) vkDestroyPipeline(d, p, nullptr);
    visibility_.clear();
    vkDestroyPipeline(d, background, nullptr);
    background = VK_NULL_HANDLE;
    for (auto& [key, p] : visibilityShade_) vkDestroyPipeline(d, p, nullptr);
    visibilityShade_.clear();
}

void RenderPipelines::ensureSamples(VkSampleCountFlagBits s) {
    if (background && s == samples) return;
    destroyColorPipelines();
    samples = s;
    background = buildColor(false, true, FEATURE_ALL);
}

VkPipeline RenderPipelines::visibilityShade(int features) {
    auto it = visibilityShade_.find(features);
    if (it != visibilityShade_.end()) return it->second;
    return visibilityShade_[features] = buildVisibilityShade(features);
}

VkPipeline RenderPipelines::visibility(bool masked, int features) {
    const int key = (masked ? features : 0) * 2 + (masked ? 1 : 0);
    auto it = visibility_.find(key);
    if (it != visibility_.end()) return it->second;
    return visibility_[key] = buildVisibility(masked, features);
}

VkPipeline RenderPipelines::color(bool blended, int features) {
    const int key = features * 2 + (blended ? 1 : 0);
    auto it = color_.find(key);
    if (it != color_.end()) return it->second;
    return color_[key] = buildColor(blended, false, features);
}

namespace {

struct VertexInput {
    std::array<VkVertexInputBindingDescription, 2> bindings{};
    std::array<VkVertexInputAttributeDescription, 5> attributes{};
    VkPipelineVertexInputStateCreateInfo state{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};

    explicit VertexInput(bool full) {
        bindings[0] = {0, sizeof(glm::vec3), VK_VERTEX_INPUT_RATE_VERTEX};
        bindings[1] = {1, sizeof(VertexAttributes), VK_VERTEX_INPUT_RATE_VERTEX};
        attributes[0] = {0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0};
        attributes[1] = {1, 1, VK_FORMAT_R32G32B32_SFLOAT, offsetof(VertexAttributes, normal)};
        attributes[2] = {2, 1, VK_FORMAT_R32G32_SFLOAT, offsetof(VertexAttributes, uv)};
        attributes[3] = {3, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(VertexAttributes, tangent)};
        attributes[4] = {4, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(VertexAttributes, color)};
        state.vertexBindingDescriptionCount = full ? 2 : 1;
        state.pVertexBindingDescriptions = bindings.data();
        state.vertexAttributeDescriptionCount = full ? 5 : 1;
        state.pVertexAttributeDescriptions = attributes.data();
    }
};

VkPipelineShaderStageCreateInfo stage(VkShaderStageFlagBits s, VkShaderModule m) {
    VkPipelineShaderStageCreateInfo i{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    i.stage = s;
    i.module = m;
    i.pName = "main";
    return i;
}

// The fixed-function state every pipeline here shares (triangle lists, one dynamic viewport and
// scissor, filled polygons, depth test LESS); each builder changes what differs, then create().
struct GraphicsState {
    VkPipelineInputAssemblyStateCreateInfo ia{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    VkPipelineViewportStateCreateInfo vp{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    VkPipelineRasterizationStateCreateInfo rs{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    VkPipelineMultisampleStateCreateInfo ms{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    VkPipelineDepthStencilStateCreateInfo ds{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    VkPipelineColorBlendStateCreateInfo cb{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    std::vector<VkDynamicState> dynamic = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dy{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};

    GraphicsState() {
        ia.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
        vp.viewportCount = 1;
        vp.scissorCount = 1;
        rs.polygonMode = VK_POLYGON_MODE_FILL;
        rs.cullMode = VK_CULL_MODE_NONE;
        rs.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
        rs.lineWidth = 1.0f;
        ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
        ds.depthTestEnable = VK_TRUE;
        ds.depthWriteEnable = VK_TRUE;
        ds.depthCompareOp = VK_COMPARE_OP_LESS;
        rendering.depthAttachmentFormat = kDepthFormat;
    }

    VkPipeline create(VkDevice device, const std::vector<VkPipelineShaderStageCreateInfo>& stages,
                      const VkPipelineVertexInputStateCreateInfo& vertexInput, VkPipelineLayout layout) {
        dy.dynamicStateCount = static_cast<std::uint32_t>(dynamic.size());
        dy.pDynamicStates = dynamic.data();
        VkGraphicsPipelineCreateInfo ci{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
        ci.pNext = &rendering;
        ci.stageCount = static_cast<std::uint32_t>(stages.size());
        ci.pStages = stages.data();
        ci.pVertexInputState = &vertexInput;
        ci.pInputAssemblyState = &ia;
        ci.pViewportState = &vp;
        ci.pRasterizationState = &rs;
        ci.pMultisampleState = &ms;
        ci.pDepthStencilState = &ds;
        ci.pColorBlendState = &cb;
        ci.pDynamicState = &dy;
        ci.layout = layout;
        VkPipeline p = VK_NULL_HANDLE;
        VK_CHECK(vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &ci, nullptr, &p));
        return p;
    }
};

}  // namespace

VkPipeline RenderPipelines::buildColor(bool blended, bool backgroundPass, int features) {
    std::vector<VkPipelineShaderStageCreateInfo> stages = {
        stage(VK_SHADER_STAGE_VERTEX_BIT, backgroundPass ? bgVert_ : pbrVert_),
        stage(VK_SHADER_STAGE_FRAGMENT_BIT, backgroundPass ? bgFrag_ : pbrFrag_)};
    VkSpecializationMapEntry entry{0, 0, sizeof(int)};
    VkSpecializationInfo spec{1, &entry, sizeof(int), &features};
    if (!backgroundPass)
        for (auto& st : stages) st.pSpecializationInfo = &spec;
    VertexInput vi(true);
    VkPipelineVertexInputStateCreateInfo emptyInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    GraphicsState g;
    if (!backgroundPass) g.dynamic.insert(g.dynamic.end(), {VK_DYNAMIC_STATE_CULL_MODE, VK_DYNAMIC_STATE_FRONT_FACE});
    g.ms.rasterizationSamples = samples;
    g.ds.depthTestEnable = backgroundPass ? VK_FALSE : VK_TRUE;
    g.ds.depthWriteEnable = (backgroundPass || blended) ? VK_FALSE : VK_TRUE;
    VkPipelineColorBlendAttachmentState ba{};
    ba.colorWriteMask =
        VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
    if (blended) {
        // Premultiplied in (shading.glsl scales what the alpha covers) and in the target:
        // colour = src + (1-a)*dst, alpha "over".
        ba.blendEnable = VK_TRUE;
        ba.srcColorBlendFactor = VK_BLEND_FACTOR_ONE;
        ba.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
        ba.colorBlendOp = VK_BLEND_OP_ADD;
        ba.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
        ba.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
        ba.alphaBlendOp = VK_BLEND_OP_ADD;
    }
    g.cb.attachmentCount = 1;
    g.cb.pAttachments = &ba;
    VkFormat color = kColorFormat;
    g.rendering.colorAttachmentCount = 1;
    g.rendering.pColorAttachmentFormats = &color;
    // Cull mode and winding are dynamic per draw (double-sided materials, mirroring transforms).
    return g.create(device_->handle(), stages, backgroundPass ? emptyInput : vi.state, pbrLayout);
}

VkPipeline RenderPipelines::buildVisibility(bool masked, int features) {
    std::vector<VkPipelineShaderStageCreateInfo> stages = {
        stage(VK_SHADER_STAGE_VERTEX_BIT, masked ? pbrVert_ : visibilityVert_),
        stage(VK_SHADER_STAGE_FRAGMENT_BIT, masked ? visibilityMaskedFrag_ : visibilityFrag_)};
    VkSpecializationMapEntry entry{0, 0, sizeof(int)};
    VkSpecializationInfo spec{1, &entry, sizeof(int), &features};
    if (masked)
        for (auto& st : stages) st.pSpecializationInfo = &spec;
    VertexInput vi(masked);
    GraphicsState g;
    g.dynamic.insert(g.dynamic.end(), {VK_DYNAMIC_STATE_CULL_MODE, VK_DYNAMIC_STATE_FRONT_FACE});
    g.ms.rasterizationSamples = samples;
    VkPipelineColorBlendAttachmentState ba{};
    ba.colorWriteMask = VK_COLOR_COMPONENT_R_BIT;
    g.cb.attachmentCount = 1;
    g.cb.pAttachments = &ba;
    VkFormat format = kVisibilityFormat;
    g.rendering.colorAttachmentCount = 1;
    g.rendering.pColorAttachmentFormats = &format;
    return g.create(device_->handle(), stages, vi.state, pbrLayout);
}

VkPipeline RenderPipelines::buildVisibilityShade(int features) {
    VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    ci.stage = stage(VK_SHADER_STAGE_COMPUTE_BIT, samples == VK_SAMPLE_COUNT_1_BIT ? visibilityShade1x_ : visibilityShadeMs_);
    VkSpecializationMapEntry entry{0, 0, sizeof(int)};
    VkSpecializationInfo spec{1, &entry, sizeof(int), &features};
    ci.stage.pSpecializationInfo = &spec;
    ci.layout = visibilityShadeLayout;
    VkPipeline p = VK_NULL_HANDLE;
    VK_CHECK(vkCreateComputePipelines(device_->handle(), VK_NULL_HANDLE, 1, &ci, nullptr, &p));
    return p;
}

VkPipeline RenderPipelines::buildShadow(bool masked) {
    std::vector<VkPipelineShaderStageCreateInfo> stages = {
        stage(VK_SHADER_STAGE_VERTEX_BIT, masked ? shadowMaskedVert_ : shadowVert_)};
    if (masked) stages.push_back(stage(VK_SHADER_STAGE_FRAGMENT_BIT, shadowMaskedFrag_));
    VertexInput vi(false);
    if (masked) {  // positions (binding 0) and the UVs (location 2 of binding 1)
        vi.attributes[1] = vi.attributes[2];
        vi.state.vertexBindingDescriptionCount = 2;
        vi.state.vertexAttributeDescriptionCount = 2;
    }
    GraphicsState g;  // rs.cullMode NONE: both sides cast, no winding assumptions about casters
    g.rs.depthBiasEnable = VK_TRUE;
    g.rs.depthBiasConstantFactor = 2.0f;
    g.rs.depthBiasSlopeFactor = 2.0f;
    return g.create(device_->handle(), stages, vi.state, masked ? shadowMaskedLayout : shadowLayout);
}

}  // namespace heliograph::render
