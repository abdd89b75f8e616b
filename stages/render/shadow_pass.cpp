#include "stages/render/shadow_pass.h"

#include <algorithm>

#include "shaders/render/render_interface.h"

namespace heliograph::render {

std::uint32_t shadowMapSize(const RenderSettings& s) {
    return s.shadowMapSize ? s.shadowMapSize : std::clamp(2 * std::max(s.width, s.height), 512u, 2048u);
}

ShadowMap createShadowMap(const std::shared_ptr<const gpu::Device>& device, std::uint32_t size) {
    ShadowMap map;
    map.depth = std::make_unique<Attachment>(
        device, size, size, kDepthFormat, VK_SAMPLE_COUNT_1_BIT,
        VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT);
    const VkImage image = map.depth->image;
    device->submitAndWait([&](VkCommandBuffer cmd) {
        transition(cmd, image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
        const VkClearDepthStencilValue far{1.0f, 0};
        const VkImageSubresourceRange range{VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
        vkCmdClearDepthStencilImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &far, 1, &range);
        transition(cmd, image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    });
    return map;
}

namespace {

void beginShadowRendering(VkCommandBuffer cmd, const Attachment& depth) {
    transition(cmd, depth.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
               VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
    const VkRenderingAttachmentInfo da{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                       .imageView = depth.view,
                                       .imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                                       .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
                                       .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                                       .clearValue = {.depthStencil = {1.0f, 0}}};
    const VkRenderingInfo ri{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                             .renderArea = {{0, 0}, {depth.width, depth.height}},
                             .layerCount = 1,
                             .pDepthAttachment = &da};
    vkCmdBeginRendering(cmd, &ri);
    const VkViewport vp{0, 0, float(depth.width), float(depth.height), 0.0f, 1.0f};
    const VkRect2D sc{{0, 0}, {depth.width, depth.height}};
    vkCmdSetViewport(cmd, 0, 1, &vp);
    vkCmdSetScissor(cmd, 0, 1, &sc);
}

}  // namespace

void recordShadowPass(VkCommandBuffer cmd, const RenderPipelines& pipelines, ShadowMap& map, const UploadedScene& scene,
                      const SceneSets& sets, const glm::dmat4& lightViewProj, const glm::dmat4& objectSpin) {
    const auto wanted = std::make_pair(lightViewProj, objectSpin);
    if (map.contents == wanted) return;
    beginShadowRendering(cmd, *map.depth);
    VkPipeline current = VK_NULL_HANDLE;
    for (const Draw& d : scene.draws) {
        if (d.blended) continue;  // blended surfaces let light through (no coverage in the map)
        auto caster = scene.shadowCasters.find(d.mesh);
        const GpuMesh& gm = caster != scene.shadowCasters.end() ? caster->second : scene.meshes.at(d.mesh);
        // Masked materials cut their shadow out where the main pass cuts the surface out.
        const VkPipeline p = d.masked ? pipelines.shadowMasked : pipelines.shadow;
        const VkPipelineLayout layout = d.masked ? pipelines.shadowMaskedLayout : pipelines.shadowLayout;
        if (p != current) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, current = p);
        if (d.masked)
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &sets.materials[d.material], 0,
                                    nullptr);
        const gpu_layout::ShadowPush push{.lightModelViewProj = glm::mat4(lightViewProj * objectSpin * d.world)};
        vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), &push);
        const VkDeviceSize zeros[2] = {0, 0};
        const VkBuffer vbs[2] = {gm.buffers.positions->handle(), gm.buffers.attributes->handle()};
        vkCmdBindVertexBuffers(cmd, 0, d.masked ? 2 : 1, vbs, zeros);
        vkCmdBindIndexBuffer(cmd, gm.buffers.indices->handle(), 0, VK_INDEX_TYPE_UINT32);
        const auto& r = gm.ranges[d.range];
        vkCmdDrawIndexed(cmd, r.indexCount, 1, gm.indexBase + r.firstIndex, std::int32_t(gm.vertexBase), 0);
    }
    vkCmdEndRendering(cmd);
    transition(cmd, map.depth->image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
               VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    map.contents = wanted;
}

}  // namespace heliograph::render
