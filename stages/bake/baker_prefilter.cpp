// Pass 3, the prefiltered GGX mips 1.. (mip 0, the mirror, is written with the residual):
// exact sums over a small residual mip where the lobe is wide (--prefilter hybrid), elsewhere
// filtered importance sampling of the residual plus the bright texels' exact sum, evaluated on a
// coarser cube where the lobe allows and interpolated in log space (--lobe-texels).
#include <fmt/format.h>

#include "stages/bake/baker_internal.h"
#include "stages/bake/sample_tables.h"

namespace heliograph::bake {

using gpu::DescriptorWrite;

void Baker::bakePrefiltered(const gpu::Texture& prefiltered, const Residual& residual, const BakeSettings& settings,
                            const BakePlan& plan, std::vector<PassTiming>& passes) {
    const std::uint32_t size = prefiltered.desc().width, lights = residual.bright.count();
    for (std::uint32_t m = 1; m < plan.prefilteredMips; ++m) {
        const double roughness = mipRoughness(m, plan.prefilteredMips);
        const std::string name = fmt::format("prefilter_mip{}", m);
        // Exact sums where the lobe is wide and the mip small enough for one to be cheap.
        std::uint32_t q =
            settings.prefilterMethod == PrefilterMethod::Hybrid && (size >> m) <= settings.maxExactOutputSize
                ? exactSourceSize(roughness, settings.maxExactSourceSize, size)
                : 0u;
        if (q)
            passes.push_back(runExact(name, *residual.env, q, prefiltered, m, true, float(roughness * roughness),
                                      residual, nullptr));
        else
            passes.push_back(runSampledPrefilter(name, prefiltered, m, roughness, residual, settings, plan));
    }
}

PassTiming Baker::runSampledPrefilter(const std::string& name, const gpu::Texture& prefiltered, std::uint32_t m,
                                      double roughness, const Residual& residual, const BakeSettings& settings,
                                      const BakePlan& plan) {
    const std::uint32_t size = prefiltered.desc().width, lights = residual.bright.count();
    SampleTable table = ggxSamples(settings.prefilterSamples, roughness, size, plan.envMips,
                                   settings.filteredImportanceSampling,
                                   settings.maxLightTexels > 0 ? kFisLodBiasResidual : kFisLodBiasPlain);
    auto buf = tableBuffer(device_, table.data);
    // W = E[NoL+] under the GGX pdf, estimated by the same samples, so the sampled and the
    // exact parts share one normalisation.
    const double w = table.weightSum / settings.prefilterSamples;
    const std::uint32_t mipSize = std::max(1u, size >> m);
    const std::uint32_t evalSize = sampledEvaluationSize(roughness, mipSize, settings.lobeTexels);
    // Evaluated at the mip's size, or on a coarser cube and interpolated (lobeTexels).
    std::shared_ptr<const gpu::Texture> coarse;
    if (evalSize < mipSize) coarse = pool_->allocCubemap(evalSize, kWorkFormat, 1, kCubeUsage);
    // The bright texels are summed at the mip's own size (bake_settings.h says why).
    const bool lightsCoarse = !coarse;
    VkDescriptorSet set = p_->convolve.makeSet(
        {DescriptorWrite::sampled(residual.env->view(), p_->cubeSampler, kGeneral),
         DescriptorWrite::storageImage(coarse ? coarse->storageView(0) : prefiltered.storageView(m)),
         DescriptorWrite::storageBuffer(buf->handle()), DescriptorWrite::storageBuffer(residual.lights->handle()),
         DescriptorWrite::storageBuffer(residual.cones->handle()), DescriptorWrite::storageBuffer(residual.cells->handle())});
    ConvolvePush push{.faceSize = evalSize,
                      .sampleCount = table.count,
                      .rotatePerTexel = settings.rotatePerTexel ? 1u : 0u,
                      .weightScale = float(1.0 / table.weightSum),
                      .logOutput = coarse ? 1u : 0u,
                      .lightCount = lightsCoarse ? lights : 0u,
                      .lightScale = float(1.0 / (4.0 * w)),
                      .alpha = float(roughness * roughness)};
    VkDescriptorSet interpolateSet = VK_NULL_HANDLE;
    if (coarse)
        interpolateSet = p_->interpolatePrefilter.makeSet(
            {DescriptorWrite::sampled(coarse->view(), p_->cubeSampler, kGeneral),
             DescriptorWrite::storageImage(prefiltered.storageView(m)),
             DescriptorWrite::storageBuffer(residual.lights->handle()),
             DescriptorWrite::storageBuffer(residual.cones->handle()),
             DescriptorWrite::storageBuffer(residual.cells->handle())});
    InterpolatePrefilterPush ip{.faceSize = mipSize,
                                .lightCount = lightsCoarse ? 0u : lights,
                                .lightScale = push.lightScale,
                                .alpha = push.alpha};
    return runPass(name, [&](VkCommandBuffer cmd) {
        if (coarse) gpu::imageBarrier(cmd, *coarse, VK_IMAGE_LAYOUT_UNDEFINED, kGeneral);
        p_->convolve.bind(cmd, set, &push, sizeof push);
        p_->convolve.dispatch2D(cmd, push.faceSize, push.faceSize, 6);
        if (!coarse) return;
        gpu::computeToComputeBarrier(cmd);
        p_->interpolatePrefilter.bind(cmd, interpolateSet, &ip, sizeof ip);
        p_->interpolatePrefilter.dispatch2D(cmd, mipSize, mipSize, 6);
    });
}

PassTiming Baker::runExact(const std::string& name, const gpu::Texture& env, std::uint32_t srcSize,
                           const gpu::Texture& dst, std::uint32_t dstMip, bool ggx, float alpha,
                           const Residual& residual, const std::function<void(VkCommandBuffer)>& before) {
    const std::uint32_t lightCount = residual.bright.count();
    // The source mip whose faces are srcSize texels wide.
    std::uint32_t srcMip = 0;
    while ((env.desc().width >> srcMip) > srcSize) ++srcMip;
    auto buf = tableBuffer(device_, cubeTexelTable(srcSize));
    auto cones = tableBuffer(device_, cubeTileCones(srcSize));
    VkDescriptorSet set = p_->convolveExact.makeSet(
        {DescriptorWrite::sampled(env.storageView(srcMip), p_->nearestSampler, kGeneral),
         DescriptorWrite::storageImage(dst.storageView(dstMip)), DescriptorWrite::storageBuffer(buf->handle()),
         DescriptorWrite::storageBuffer(cones->handle()), DescriptorWrite::storageBuffer(residual.lights->handle()),
         DescriptorWrite::storageBuffer(residual.cells->handle())});
    ConvolveExactPush push{.faceSize = std::max(1u, dst.desc().width >> dstMip),
                           .srcSize = srcSize,
                           .ggx = ggx ? 1u : 0u,
                           .alpha = alpha,
                           .lightCount = lightCount};
    return runPass(name, [&](VkCommandBuffer cmd) {
        if (before) before(cmd);
        p_->convolveExact.bind(cmd, set, &push, sizeof push);
        p_->convolveExact.dispatch2D(cmd, push.faceSize, push.faceSize, 6);
    });
}

}  // namespace heliograph::bake
