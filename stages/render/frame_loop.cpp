#include "stages/render/frame_loop.h"

#include <chrono>
#include <cstring>

#include "pipeline/core/error.h"
#include "stages/render/main_pass.h"
#include "stages/render/shadow_casters.h"
#include "stages/render/visibility_pass.h"

namespace heliograph::render {

namespace gl = gpu_layout;

std::unique_ptr<PreparedScene> prepareScene(RenderDevice& r, const scene::Scene& scene, const RenderSettings& s) {
    auto p = std::make_unique<PreparedScene>();
    const std::uint32_t mapSize = shadowMapSize(s);
    p->scene = uploadScene(r.device, scene, s, mapSize);
    p->shadow = createShadowMap(r.device, mapSize);
    p->sets = createSceneSets(r, p->scene.materials, p->scene.draws, *p->shadow.depth, p->scene.warnings);
    return p;
}

FrameSetup frameSetup(const UploadedScene& scene, std::uint32_t index, const RenderSettings& s) {
    // The turntable: one angle, applied to whichever of camera, object or environment spins.
    const glm::dvec3 up = upVector(scene.cameras.upAxis);
    const double degrees = turntableDegrees(index, s.frames);
    const BaseCamera base = chooseCamera(scene.cameras, s, scene.sphere);
    const double aspect = double(s.width) / double(s.height);
    FrameSetup f;
    f.view = frameView(base, scene.sphere, up, s.spin == RenderSettings::Spin::Camera ? degrees : 0.0, aspect);
    f.viewProj = f.view.proj * f.view.view;
    if (s.spin == RenderSettings::Spin::Object) f.objectSpin = spinAbout(up, scene.sphere.center, degrees);
    f.envToWorld = glm::dmat3(s.environmentRotation);
    if (s.spin == RenderSettings::Spin::Environment)
        f.envToWorld = glm::dmat3(spinAbout(up, glm::dvec3(0), degrees)) * f.envToWorld;
    f.lights = buildLights(scene.lights, s, keyLightDirection(base, up));
    f.shadowPass = f.lights.shadowedDirection.has_value() && !scene.draws.empty();
    if (f.shadowPass) f.lightViewProj = shadowViewProj(*f.lights.shadowedDirection, scene.sphere, up);
    // Cluster cones test against an eye point: a perspective projection only.
    f.culling = {.enabled = f.view.proj[2][3] == -1.0 && f.view.proj[3][3] == 0.0,
                 .eye = f.view.eye,
                 .objectSpin = f.objectSpin};
    return f;
}

int backgroundMode(const RenderSettings& s, bool haveEnvironment) {
    if (s.background == RenderSettings::Background::Transparent) return BACKGROUND_TRANSPARENT;
    if (s.background == RenderSettings::Background::Color || !haveEnvironment) return BACKGROUND_COLOR;
    return BACKGROUND_ENVIRONMENT;
}

gl::FrameUniforms frameUniforms(const FrameSetup& f, const RenderSettings& s, const Environment* env,
                                const SceneSphere& sphere, std::uint32_t shadowMapSize) {
    const float texelWorld = float(shadowTexelWorld(sphere.radius, shadowMapSize));
    return {
        .viewProj = glm::mat4(f.viewProj),
        .invViewProj = glm::mat4(glm::inverse(f.viewProj)),
        .shadowViewProj = glm::mat4(f.lightViewProj),
        .envFromWorld = glm::mat4(glm::mat3(glm::transpose(f.envToWorld))),
        .cameraPos = glm::vec4(glm::vec3(f.view.eye), 1.0f),
        .ambient = glm::vec4(s.ambient, 0.0f),
        .envScale = glm::vec4(s.environmentTint * (env ? env->intensity : 1.0f), 0.0f),
        .ibl = glm::vec4(env ? 1.0f : 0.0f, env ? float(env->prefiltered_mip_count) : 1.0f, f.shadowPass ? 1.0f : 0.0f,
                         float(backgroundMode(s, env != nullptr))),
        .shadow = glm::vec4(1.0f / float(shadowMapSize), 0.0005f, 1.5f * texelWorld, 1.0f),
        .backgroundColor = glm::vec4(s.backgroundColor, 1.0f),
        .shading = glm::vec4(s.energyCompensation ? 1.0f : 0.0f, 0.0f, 0.0f, 0.0f),
    };
}

MainPassChoice chooseMainPass(const gpu::Device& device, const UploadedScene& scene, VkSampleCountFlagBits samples) {
    std::string why = !scene.forwardReason.empty() ? scene.forwardReason : visibilityUnsupportedReason(device, samples);
    if (why.empty()) return {MainPass::Visibility, {}};
    return {MainPass::Forward, std::move(why)};
}

namespace {

// This frame's uniforms into the scene's buffers (the previous frame has completed).
void writeUniforms(const PreparedScene& p, const FrameSetup& f, const RenderSettings& s, const Environment* env) {
    const SceneSets& sets = *p.sets;
    const gl::FrameUniforms frame = frameUniforms(f, s, env, p.scene.sphere, p.shadow.depth->width);
    std::memcpy(sets.frameUbo->mapped(), &frame, sizeof(frame));
    std::memcpy(sets.lightsUbo->mapped(), &f.lights.uniforms, sizeof(f.lights.uniforms));
    auto* slots = static_cast<std::uint8_t*>(sets.drawUbo->mapped());
    for (std::size_t i = 0; i < p.scene.draws.size(); ++i) {
        const Draw& d = p.scene.draws[i];
        const gl::DrawUniforms du = drawUniforms(d, p.scene.meshes.at(d.mesh), f.objectSpin);
        std::memcpy(slots + i * sets.drawStride, &du, sizeof(du));
    }
}

glm::vec4 clearColor(int background, const RenderSettings& s) {
    if (background == BACKGROUND_TRANSPARENT) return glm::vec4(0.0f);
    if (background == BACKGROUND_COLOR) return glm::vec4(s.backgroundColor, 1.0f);
    return glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
}

void recordVisibilityPath(VkCommandBuffer cmd, RenderDevice& r, const PreparedScene& p, const FrameTargets& t,
                          const FrameSetup& f, const MainPassDraws& draws) {
    const SceneSets& sets = *p.sets;
    recordVisibilityRaster(cmd, *r.pipelines, t, draws);
    const VisibilityShading shading{.frameSet = sets.frame,
                                    .visibilitySet = r.visibilitySet,
                                    .lightsSet = sets.lights,
                                    .materialSets = sets.materials,
                                    .drawCount = std::uint32_t(p.scene.draws.size()),
                                    .drawStride = sets.drawStride,
                                    .samples = t.samples,
                                    .width = t.width,
                                    .height = t.height};
    recordVisibilityShading(
        cmd, *r.pipelines, shading,
        materialRegions(p.scene.draws, p.scene.meshes, f.viewProj, f.objectSpin, t.width, t.height));
}

// Tone mapping and sRGB encoding into targets.display, the linear copy when kept, and a barrier
// that makes both visible to the host after the fence.
void recordDisplayAndReadback(VkCommandBuffer cmd, const RenderDevice& r, const FrameTargets& t,
                              const RenderSettings& s, bool keepLinear) {
    const gl::DisplayPush push{.size = glm::ivec4(int(t.width), int(t.height), int(s.tonemap), 0),
                               .params = glm::vec4(std::exp2(s.exposure), 0.0f, 0.0f, 0.0f)};
    r.display->bind(cmd, t.displaySet, &push, sizeof(push));
    r.display->dispatch2D(cmd, t.width, t.height, 1);
    if (keepLinear) {
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {t.width, t.height, 1};
        vkCmdCopyImageToBuffer(cmd, t.resolved->image, VK_IMAGE_LAYOUT_GENERAL, t.readback->handle(), 1, &region);
    }
    const VkMemoryBarrier2 toHost{.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2,
                                  .srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                                  .srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT,
                                  .dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT,
                                  .dstAccessMask = VK_ACCESS_2_HOST_READ_BIT};
    const VkDependencyInfo di{
        .sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO, .memoryBarrierCount = 1, .pMemoryBarriers = &toHost};
    vkCmdPipelineBarrier2(cmd, &di);
}

RenderedFrame readFrame(const FrameTargets& t, std::uint32_t index, bool keepLinear) {
    RenderedFrame out{.index = index, .width = t.width, .height = t.height};
    const std::size_t pixels = std::size_t(t.width) * t.height;
    if (keepLinear) {
        const float* src = static_cast<const float*>(t.readback->mapped());
        out.linearRgba.assign(src, src + pixels * 4);
    }
    const auto* rgba8 = static_cast<const std::uint8_t*>(t.display->mapped());
    out.srgba8.assign(rgba8, rgba8 + pixels * 4);
    return out;
}

}  // namespace

RenderedFrame renderFrame(RenderDevice& r, PreparedScene& p, FrameTargets& t, std::uint32_t index,
                          const RenderSettings& s, const EnvironmentPtr& env, bool keepLinear) {
    const auto wallStart = std::chrono::steady_clock::now();
    if (s.width == 0 || s.height == 0) throw InputError("--size", "the image size must be positive");
    const VkSampleCountFlagBits samples = sampleBits(supportedSamples(*r.device, s.msaa));
    r.pipelines->ensureSamples(samples);
    const MainPass pass = chooseMainPass(*r.device, p.scene, samples).pass;
    ensureTargets(r, t, s.width, s.height, samples, pass);
    bindEnvironment(r, *p.sets, env);
    if (pass == MainPass::Visibility)
        writeVisibilitySet(
            *r.device, r.visibilitySet, r.idsSampler,
            {.ids = *t.ids, .resolved = *t.resolved, .drawUniforms = *p.sets->drawUbo, .geometry = p.scene.buffers});

    const FrameSetup f = frameSetup(p.scene, index, s);
    writeUniforms(p, f, s, env.get());
    const std::vector<std::size_t> order = drawOrder(p.scene.draws, p.scene.meshes, f.objectSpin, f.view.view);
    const MainPassDraws draws{.scene = p.scene, .sets = *p.sets, .order = order, .culling = f.culling};
    const int background = backgroundMode(s, env != nullptr);
    r.device->submitAndWait([&](VkCommandBuffer cmd) {
        r.timer->reset(cmd);
        r.timer->begin(cmd, "frame");
        if (f.shadowPass)
            recordShadowPass(cmd, *r.pipelines, p.shadow, p.scene, *p.sets, f.lightViewProj, f.objectSpin);
        if (pass == MainPass::Visibility)
            recordVisibilityPath(cmd, r, p, t, f, draws);
        else
            recordForwardPass(cmd, *r.pipelines, t, draws, background == BACKGROUND_ENVIRONMENT,
                              clearColor(background, s));
        recordDisplayAndReadback(cmd, r, t, s, keepLinear);
        r.timer->end(cmd);
    });

    RenderedFrame out = readFrame(t, index, keepLinear);
    for (const auto& [name, ms] : r.timer->results()) out.gpuMs += ms;
    out.wallMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wallStart).count();
    return out;
}

}  // namespace heliograph::render
