// The public entry: a device's RenderDevice, the scene last prepared and the frame targets,
// composed; each step is a free function of its own file.
#include "stages/render/turntable.h"

#include <stdexcept>

#include "stages/render/frame_loop.h"

namespace heliograph::render {

namespace gl = gpu_layout;
static_assert(sizeof(gl::FrameUniforms) % 16 == 0 && sizeof(gl::DrawUniforms) % 16 == 0 &&
              sizeof(gl::MaterialUniforms) % 16 == 0 && sizeof(gl::LightUniforms) % 16 == 0);

std::string describe(const MainPassChoice& c) {
    return c.pass == MainPass::Visibility ? "visibility" : "forward (" + c.forwardReason + ")";
}

TurntableRenderer::TurntableRenderer(std::shared_ptr<const gpu::Device> device, std::shared_ptr<gpu::TexturePool> pool)
    : device_(createRenderDevice(std::move(device), std::move(pool))), targets_(std::make_unique<FrameTargets>()) {}

TurntableRenderer::~TurntableRenderer() = default;

void TurntableRenderer::setScene(const scene::Scene& scene, const RenderSettings& settings) {
    scene_.reset();  // the previous scene's GPU memory goes before the next one's arrives
    scene_ = prepareScene(*device_, scene, settings);
}

RenderedFrame TurntableRenderer::renderFrame(std::uint32_t index, const RenderSettings& settings,
                                             const EnvironmentPtr& env, bool keepLinear) {
    if (!scene_) throw std::logic_error("TurntableRenderer::renderFrame before setScene");
    return render::renderFrame(*device_, *scene_, *targets_, index, settings, env, keepLinear);
}

const std::vector<std::string>& TurntableRenderer::warnings() const {
    static const std::vector<std::string> none;
    return scene_ ? scene_->scene.warnings : none;
}

std::vector<std::uint32_t> TurntableRenderer::pipelineLayoutSetCounts() const {
    return device_->pipelines->layoutSetCounts();
}

std::uint32_t TurntableRenderer::effectiveMsaa(std::uint32_t requested) const {
    return supportedSamples(*device_->device, requested);
}

MainPassChoice TurntableRenderer::mainPass(const RenderSettings& settings) const {
    if (!scene_) throw std::logic_error("TurntableRenderer::mainPass before setScene");
    return chooseMainPass(*device_->device, scene_->scene,
                          sampleBits(supportedSamples(*device_->device, settings.msaa)));
}

}  // namespace heliograph::render
