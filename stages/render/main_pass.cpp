#include "stages/render/main_pass.h"

#include "shaders/render/render_interface.h"

namespace heliograph::render {

namespace {

// Rendering into `color` and the multisampled depth (cleared), the flipped viewport, and the
// PBR layout's shared sets 0-2 bound: the start of both main passes.
void beginMainRendering(VkCommandBuffer cmd, const RenderPipelines& pipelines, const FrameTargets& t,
                        const SceneSets& sets, const VkRenderingAttachmentInfo& color) {
    transition(cmd, t.depth->image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
               VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
    const VkRenderingAttachmentInfo da{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                       .imageView = t.depth->view,
                                       .imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                                       .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
                                       .storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE,
                                       .clearValue = {.depthStencil = {1.0f, 0}}};
    const VkRenderingInfo ri{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                             .renderArea = {{0, 0}, {t.width, t.height}},
                             .layerCount = 1,
                             .colorAttachmentCount = 1,
                             .pColorAttachments = &color,
                             .pDepthAttachment = &da};
    vkCmdBeginRendering(cmd, &ri);
    // Negative height: GL-style projection, counter-clockwise front faces, row 0 at the top.
    const VkViewport vp{0, float(t.height), float(t.width), -float(t.height), 0.0f, 1.0f};
    const VkRect2D sc{{0, 0}, {t.width, t.height}};
    vkCmdSetViewport(cmd, 0, 1, &vp);
    vkCmdSetScissor(cmd, 0, 1, &sc);
    const std::uint32_t zeroOffset = 0;
    const VkDescriptorSet shared[3] = {sets.frame, sets.draw, sets.lights};
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.pbrLayout, 0, 3, shared, 1, &zeroOffset);
}

// One draw of a main pass with the PBR layout's sets 0-2 bound: its faces, draw slot, material
// set and mesh, then a draw call per visible run; `attributes` false binds positions only.
void recordDraw(VkCommandBuffer cmd, const RenderPipelines& pipelines, const MainPassDraws& in, std::size_t i,
                bool attributes) {
    const Draw& d = in.scene.draws[i];
    const VkPipelineLayout layout = pipelines.pbrLayout;
    const GpuMesh& gm = in.scene.meshes.at(d.mesh);
    vkCmdSetCullMode(cmd, d.doubleSided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT);
    vkCmdSetFrontFace(cmd, mirrored(d) ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE);
    const std::uint32_t offset = std::uint32_t(i * in.sets.drawStride);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 1, 1, &in.sets.draw, 1, &offset);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 3, 1, &in.sets.materials[d.material], 0,
                            nullptr);
    const VkBuffer vbs[2] = {gm.buffers.positions->handle(), gm.buffers.attributes->handle()};
    const VkDeviceSize offs[2] = {0, 0};
    vkCmdBindVertexBuffers(cmd, 0, attributes ? 2 : 1, vbs, offs);
    vkCmdBindIndexBuffer(cmd, gm.buffers.indices->handle(), 0, VK_INDEX_TYPE_UINT32);
    const std::uint32_t firstIndex = gm.indexBase + gm.ranges[d.range].firstIndex;
    for (const TriangleRun& run : visibleRuns(d, gm, in.culling)) {
        const gpu_layout::RunPush push{.run = glm::ivec4(int(run.first), 0, 0, 0)};
        vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push), &push);
        vkCmdDrawIndexed(cmd, 3 * run.count, 1, firstIndex + 3 * run.first, std::int32_t(gm.vertexBase), 0);
    }
}

}  // namespace

void recordForwardPass(VkCommandBuffer cmd, RenderPipelines& pipelines, const FrameTargets& t, const MainPassDraws& in,
                       bool background, const glm::vec4& clear) {
    const bool msaa = t.msaaColor != nullptr;
    if (msaa)
        transition(cmd, t.msaaColor->image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    transition(cmd, t.resolved->image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
               VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    VkRenderingAttachmentInfo ca{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                 .imageView = msaa ? t.msaaColor->view : t.resolved->view,
                                 .imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                 .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
                                 .storeOp = msaa ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE,
                                 .clearValue = {.color = {{clear.r, clear.g, clear.b, clear.a}}}};
    if (msaa) {
        ca.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
        ca.resolveImageView = t.resolved->view;
        ca.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    }
    beginMainRendering(cmd, pipelines, t, in.sets, ca);
    if (background) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.background);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.pbrLayout, 3, 1,
                                &in.sets.materials.back(), 0, nullptr);
        vkCmdDraw(cmd, 3, 1, 0, 0);
    }
    VkPipeline current = VK_NULL_HANDLE;
    for (std::size_t i : in.order) {
        const Draw& d = in.scene.draws[i];
        const VkPipeline p = pipelines.color(d.blended, d.features);
        if (p != current) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, current = p);
        recordDraw(cmd, pipelines, in, i, true);
    }
    vkCmdEndRendering(cmd);
    transition(cmd, t.resolved->image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
               VK_IMAGE_LAYOUT_GENERAL);
}

void recordVisibilityRaster(VkCommandBuffer cmd, RenderPipelines& pipelines, const FrameTargets& t,
                            const MainPassDraws& in) {
    transition(cmd, t.ids->image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
               VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    const VkRenderingAttachmentInfo ca{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                       .imageView = t.ids->view,
                                       .imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                       .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
                                       .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                                       .clearValue = {.color = {{0.0f, 0.0f, 0.0f, 0.0f}}}};
    beginMainRendering(cmd, pipelines, t, in.sets, ca);
    VkPipeline current = VK_NULL_HANDLE;
    for (std::size_t i : in.order) {
        const Draw& d = in.scene.draws[i];
        const VkPipeline p = pipelines.visibility(d.masked, d.features);
        if (p != current) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, current = p);
        recordDraw(cmd, pipelines, in, i, d.masked);
    }
    vkCmdEndRendering(cmd);
    transition(cmd, t.ids->image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
               VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    transition(cmd, t.resolved->image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL);
}

}  // namespace heliograph::render
