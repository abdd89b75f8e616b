// Pass 2, the irradiance cube (stored as E / pi), by one of three methods: an exact sum over the
// residual's small mip plus the bright texels (the default), deringed SH9 on the host, or the
// seed's cosine-sampled estimate of the whole environment.
#include <fmt/format.h>

#include <chrono>
#include <cstring>

#include "stages/bake/baker_internal.h"
#include "stages/bake/sample_tables.h"
#include "stages/bake/spherical_harmonics.h"

namespace heliograph::bake {

using gpu::DescriptorWrite;

std::shared_ptr<const gpu::Texture> Baker::bakeIrradiance(const gpu::Texture& env, const Residual& residual,
                                                          const BakeSettings& settings, const BakePlan& plan,
                                                          std::vector<PassTiming>& passes) {
    const std::uint32_t size = env.desc().width;
    auto irradiance = pool_->allocCubemap(settings.irradianceSize, kWorkFormat, 1, kCubeUsage);
    switch (settings.irradianceMethod) {
        case IrradianceMethod::SphericalHarmonics: {
            auto start = std::chrono::steady_clock::now();
            std::uint32_t q = std::min(settings.irradianceSourceSize, size), srcMip = 0;
            while ((size >> srcMip) > q) ++srcMip;
            Sh9 sh = projectSh9(readbackLevel(env, srcMip, kGeneral), q);
            std::vector<float> texels = irradianceCubeSh9(sh, settings.irradianceSize, deringingWindow(sh));
            gpu::Buffer staging(device_, texels.size() * sizeof(float), VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
            std::memcpy(staging.mapped(), texels.data(), texels.size() * sizeof(float));
            device_->submitAndWait([&](VkCommandBuffer cmd) {
                gpu::imageBarrier(cmd, *irradiance, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
                gpu::copyBufferToTexture(cmd, staging, 0, *irradiance, 0);
                gpu::imageBarrier(cmd, *irradiance, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, kGeneral);
            });
            // CPU work: the "GPU" time reported is the wall time, so the report compares like with like.
            double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            passes.push_back(PassTiming{"irradiance", ms, ms});
            break;
        }
        case IrradianceMethod::Exact: {
            std::uint32_t q = std::min(settings.irradianceSourceSize, size);
            passes.push_back(runExact("irradiance", *residual.env, q, *irradiance, 0, false, 0.0f, residual,
                                      [&](VkCommandBuffer cmd) {
                                          gpu::imageBarrier(cmd, *irradiance, VK_IMAGE_LAYOUT_UNDEFINED, kGeneral);
                                      }));
            break;
        }
        case IrradianceMethod::Sampled: {
            SampleTable table =
                irradianceSamples(settings.irradianceSamples, size, plan.envMips, settings.filteredImportanceSampling);
            auto buf = tableBuffer(device_, table.data);
            // The seed's method: cosine samples of the whole environment, no bright-texel sum.
            auto noLights = tableBuffer(device_, std::vector<float>{});
            VkDescriptorSet set = p_->convolve.makeSet({DescriptorWrite::sampled(env.view(), p_->cubeSampler, kGeneral),
                                                        DescriptorWrite::storageImage(irradiance->storageView(0)),
                                                        DescriptorWrite::storageBuffer(buf->handle()),
                                                        DescriptorWrite::storageBuffer(noLights->handle()),
                                                        DescriptorWrite::storageBuffer(noLights->handle()),
                                                        DescriptorWrite::storageBuffer(noLights->handle())});
            ConvolvePush push{.faceSize = settings.irradianceSize,
                              .sampleCount = table.count,
                              .rotatePerTexel = settings.rotatePerTexel ? 1u : 0u,
                              .weightScale = float(1.0 / table.weightSum),
                              .logOutput = 0u,
                              .lightCount = 0u,
                              .lightScale = 0.0f,
                              .alpha = 0.0f};
            passes.push_back(runPass("irradiance", [&](VkCommandBuffer cmd) {
                gpu::imageBarrier(cmd, *irradiance, VK_IMAGE_LAYOUT_UNDEFINED, kGeneral);
                p_->convolve.bind(cmd, set, &push, sizeof push);
                p_->convolve.dispatch2D(cmd, push.faceSize, push.faceSize, 6);
            }));
            break;
        }
    }
    return irradiance;
}

}  // namespace heliograph::bake
