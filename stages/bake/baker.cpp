#include "stages/bake/baker.h"

#include <Imath/half.h>
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <numbers>

#include "pipeline/core/error.h"
#include "pipeline/gpu/buffer.h"
#include "pipeline/gpu/gpu_timer.h"
#include "pipeline/gpu/vk_check.h"
#include "shaders/common/bake_interface.h"
#include "stages/bake/light_extraction.h"
#include "stages/bake/sample_tables.h"
#include "stages/bake/spherical_harmonics.h"

namespace heliograph::bake {
namespace {

using gpu::DescriptorWrite;

constexpr VkFormat kWorkFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr VkImageUsageFlags kCubeUsage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                         VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
constexpr VkImageLayout kGeneral = VK_IMAGE_LAYOUT_GENERAL;
constexpr VkImageLayout kReadOnly = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;

template <typename T>
std::unique_ptr<gpu::Buffer> tableBuffer(const std::shared_ptr<const gpu::Device>& device, const std::vector<T>& data) {
    auto b = std::make_unique<gpu::Buffer>(device, std::max<VkDeviceSize>(16, data.size() * sizeof(T)),
                                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    if (!data.empty()) b->write(std::span<const T>(data));
    return b;
}

}  // namespace

struct Baker::Pipelines {
    gpu::ComputePipeline equirect, downsample, splitBright, convolve, interpolatePrefilter, convolveExact, brdf, sky;
    VkSampler equirectSampler, cubeSampler, nearestSampler;
    gpu::GpuTimer timer;
    const gpu::Device& device;

    explicit Pipelines(const std::shared_ptr<const gpu::Device>& d)
        : equirect(d, "bake/equirect_to_cube.comp",
                   {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                   sizeof(EquirectToCubePush)),
          downsample(d, "bake/downsample_cube.comp",
                     {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                     sizeof(DownsamplePush)),
          splitBright(d, "bake/split_bright.comp",
                      {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                       VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                      sizeof(SplitBrightPush)),
          convolve(d, "bake/convolve.comp",
                   {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                    VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                    VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                   sizeof(ConvolvePush)),
          interpolatePrefilter(d, "bake/interpolate_prefilter.comp",
                               {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                                VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                               sizeof(InterpolatePrefilterPush)),
          convolveExact(
              d, "bake/convolve_exact.comp",
              {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
               VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
              sizeof(ConvolveExactPush)),
          brdf(d, "bake/brdf_lut.comp", {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
               sizeof(BrdfLutPush)),
          sky(d, "bake/sky.comp", {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}, sizeof(SkyPush)),
          equirectSampler(gpu::createSampler(*d, VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                             VK_SAMPLER_ADDRESS_MODE_REPEAT, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                             0.0f)),
          // Bilinear within the nearest mip rather than trilinear: on lavapipe 1.4x faster for the
          // sampled prefilter at the same measured error (mip 1 of the studio HDR 0.70% / 6.2% mean
          // / max against 0.70% / 5.6%), since FIS already matches each sample's footprint.
          cubeSampler(gpu::createSampler(*d, VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                         VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                         VK_LOD_CLAMP_NONE)),
          nearestSampler(gpu::createSampler(*d, VK_FILTER_NEAREST, VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                            VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                            VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, 0.0f)),
          timer(d, 4),
          device(*d) {}

    ~Pipelines() {
        gpu::destroySampler(device, equirectSampler);
        gpu::destroySampler(device, cubeSampler);
        gpu::destroySampler(device, nearestSampler);
    }
};

Baker::Baker(std::shared_ptr<const gpu::Device> device, std::shared_ptr<gpu::TexturePool> pool)
    : device_(std::move(device)), pool_(std::move(pool)), p_(std::make_unique<Pipelines>(device_)) {}

Baker::~Baker() = default;

PassTiming Baker::runPass(const std::string& name, const std::function<void(VkCommandBuffer)>& record) {
    auto start = std::chrono::steady_clock::now();
    device_->submitAndWait([&](VkCommandBuffer cmd) {
        p_->timer.reset(cmd);
        // Passes are separate submissions: order this one after everything the last one wrote.
        gpu::computeToComputeBarrier(cmd);
        p_->timer.begin(cmd, name);
        record(cmd);
        p_->timer.end(cmd);
    });
    PassTiming t{name};
    t.wallMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    auto r = p_->timer.results();
    if (!r.empty()) t.gpuMs = r.front().second;
    return t;
}

std::shared_ptr<const gpu::Texture> Baker::uploadLatLong(const float* rgba, std::uint32_t width, std::uint32_t height) {
    const VkDeviceSize bytes = VkDeviceSize(width) * height * 16;
    auto tex =
        pool_->alloc2D(width, height, kWorkFormat, 1,
                       VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
    gpu::Buffer staging(device_, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    std::memcpy(staging.mapped(), rgba, bytes);
    device_->submitAndWait([&](VkCommandBuffer cmd) {
        gpu::imageBarrier(cmd, *tex, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
        gpu::copyBufferToTexture(cmd, staging, 0, *tex, 0);
        gpu::imageBarrier(cmd, *tex, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, kReadOnly);
    });
    return tex;
}

BakeResult Baker::bakeLatLong(const float* rgba, std::uint32_t width, std::uint32_t height,
                              const BakeSettings& settings, std::shared_ptr<const gpu::Texture> brdfLut,
                              const std::string& sourceName) {
    BakePlan plan = planBake(settings, width, height);
    const std::uint32_t maxWidth = device_->properties().limits.maxImageDimension2D;
    if (width > maxWidth)
        throw InputError(sourceName, fmt::format("{}x{} lat-long is wider than the device's largest 2D image ({})",
                                                 width, height, maxWidth));
    if (!pool_->fits(plan.gpuBytes)) {
        const std::uint64_t free = pool_->budget() - std::min(pool_->budget(), pool_->bytesInUse());
        const std::uint32_t h = std::min(largestLatLongHeight(settings, free), maxWidth / 2);
        throw InputError(
            sourceName, fmt::format("{}x{} lat-long needs {:.0f} MiB of GPU memory to bake at cube size {}; {:.0f} MiB "
                                    "of the device budget of {:.0f} MiB are free{}",
                                    width, height, plan.gpuBytes / 1048576.0, plan.cubeSize, free / 1048576.0,
                                    pool_->budget() / 1048576.0,
                                    h ? fmt::format(" (the largest 2:1 input that fits is {}x{})", 2 * h, h) : ""));
    }
    auto upload = std::chrono::steady_clock::now();
    auto source = uploadLatLong(rgba, width, height);
    double uploadMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - upload).count();
    BakeResult r = bakeTexture(std::move(source), settings, std::move(brdfLut), sourceName);
    r.passes.insert(r.passes.begin(), PassTiming{"upload", 0.0, uploadMs});
    return r;
}

BakeResult Baker::bakeTexture(std::shared_ptr<const gpu::Texture> equirect, const BakeSettings& settings,
                              std::shared_ptr<const gpu::Texture> brdfLut, const std::string& sourceName) {
    const std::uint32_t srcW = equirect->desc().width, srcH = equirect->desc().height;
    BakeResult result;
    result.source = equirect;
    BakePlan& plan = result.plan;
    plan = planBake(settings, srcW, srcH);
    // The source is already resident; the rest of the plan must still fit.
    if (!pool_->fits(plan.gpuBytes - 2 * std::uint64_t(srcW) * srcH * 16))
        throw InputError(sourceName,
                         fmt::format("baking at cube size {} needs {:.0f} MiB of GPU memory; the device "
                                     "budget is {:.0f} MiB",
                                     plan.cubeSize, plan.gpuBytes / 1048576.0, pool_->budget() / 1048576.0));
    p_->equirect.resetSets();
    p_->downsample.resetSets();
    p_->splitBright.resetSets();
    p_->convolve.resetSets();
    p_->interpolatePrefilter.resetSets();
    p_->convolveExact.resetSets();
    const std::uint32_t size = plan.cubeSize;

    // Pass 1: equirect -> cube mip 0.
    auto env = pool_->allocCubemap(size, kWorkFormat, plan.envMips, kCubeUsage);
    {
        EquirectToCubePush push{size, plan.subsamples, settings.intensity,
                                float(std::cos(settings.rotateDegrees * std::numbers::pi / 180.0)),
                                float(std::sin(settings.rotateDegrees * std::numbers::pi / 180.0))};
        VkDescriptorSet set = p_->equirect.makeSet({DescriptorWrite::sampled(equirect->view(), p_->equirectSampler),
                                                    DescriptorWrite::storageImage(env->storageView(0))});
        result.passes.push_back(runPass("equirect_to_cube", [&](VkCommandBuffer cmd) {
            gpu::imageBarrier(cmd, *env, VK_IMAGE_LAYOUT_UNDEFINED, kGeneral);
            p_->equirect.bind(cmd, set, &push, sizeof push);
            p_->equirect.dispatch2D(cmd, size, size, 6);
        }));
    }
    // The environment's mip chain (sampled by filtered importance sampling and by the renderer).
    result.passes.push_back(buildMips(*env, "environment_mips"));
    const bool fis = settings.filteredImportanceSampling;

    // The brightest texels are taken out of a residual cube and summed exactly by every
    // convolution (light_extraction.h): small bright sources are what sampling turns into noise
    // and what a coarse exact sum puts in the wrong place. Only the small light mip comes back to
    // the host; one pass writes the residual's mip 0 and the mirror mip 0 of the products.
    auto prefiltered = pool_->allocCubemap(size, kWorkFormat, plan.prefilteredMips, kCubeUsage);
    std::shared_ptr<const gpu::Texture> residualEnv = env;
    BrightTexels bright;
    double extractMs = 0.0;  // host side: the light mip's readback and the selection
    if (settings.maxLightTexels > 0) {
        auto start = std::chrono::steady_clock::now();
        std::uint32_t lightSize = std::min(settings.lightSourceSize, size), lightMip = 0;
        while ((size >> lightMip) > lightSize) ++lightMip;
        bright = extractBrightTexels(readbackLevel(*env, lightMip, kGeneral), lightSize, settings.maxLightTexels,
                                     settings.lightThreshold);
        if (bright.count()) residualEnv = pool_->allocCubemap(size, kWorkFormat, plan.envMips, kCubeUsage);
        extractMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    }
    {
        auto mask = tableBuffer(device_, bright.count() ? extractionMask(bright) : std::vector<std::uint32_t>{});
        const bool split = residualEnv != env;
        VkDescriptorSet set = p_->splitBright.makeSet(
            {DescriptorWrite::sampled(env->storageView(0), p_->nearestSampler, kGeneral),
             DescriptorWrite::storageImage(prefiltered->storageView(0)),
             DescriptorWrite::storageImage(split ? residualEnv->storageView(0) : prefiltered->storageView(0)),
             DescriptorWrite::storageBuffer(mask->handle())});
        SplitBrightPush push{size, split ? bright.size : 0u};
        result.passes.push_back(runPass("prefilter_mip0", [&](VkCommandBuffer cmd) {
            gpu::imageBarrier(cmd, *prefiltered, VK_IMAGE_LAYOUT_UNDEFINED, kGeneral);
            if (split) gpu::imageBarrier(cmd, *residualEnv, VK_IMAGE_LAYOUT_UNDEFINED, kGeneral);
            p_->splitBright.bind(cmd, set, &push, sizeof push);
            p_->splitBright.dispatch2D(cmd, size, size, 6);
        }));
        if (split) {
            PassTiming mips = buildMips(*residualEnv, "bright_texel_extraction");
            mips.wallMs += extractMs;
            result.passes.push_back(mips);
        }
    }
    result.brightTexels = bright.count();
    result.brightEnergyFraction = bright.energyFraction;
    auto lightBuf = tableBuffer(device_, bright.table);
    // 1e-5 rad on top: the float directions the shader tests against, not the double ones.
    auto lightCones = tableBuffer(device_, directionCones(bright.table, 8, 1e-5));

    // Pass 2: irradiance.
    auto irradiance = pool_->allocCubemap(settings.irradianceSize, kWorkFormat, 1, kCubeUsage);
    if (settings.irradianceMethod == IrradianceMethod::SphericalHarmonics) {
        auto start = std::chrono::steady_clock::now();
        std::uint32_t q = std::min(settings.irradianceSourceSize, size), srcMip = 0;
        while ((size >> srcMip) > q) ++srcMip;
        Sh9 sh = projectSh9(readbackLevel(*env, srcMip, kGeneral), q);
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
        result.passes.push_back(PassTiming{"irradiance", ms, ms});
    } else if (settings.irradianceMethod == IrradianceMethod::Exact) {
        std::uint32_t q = std::min(settings.irradianceSourceSize, size);
        result.passes.push_back(runExact(
            "irradiance", *residualEnv, q, *irradiance, 0, false, 0.0f, *lightBuf, bright.count(),
            [&](VkCommandBuffer cmd) { gpu::imageBarrier(cmd, *irradiance, VK_IMAGE_LAYOUT_UNDEFINED, kGeneral); }));
    } else {
        SampleTable table = irradianceSamples(settings.irradianceSamples, size, plan.envMips, fis);
        auto buf = tableBuffer(device_, table.data);
        // The seed's method: cosine samples of the whole environment, no bright-texel sum.
        auto noLights = tableBuffer(device_, std::vector<float>{});
        VkDescriptorSet set = p_->convolve.makeSet({DescriptorWrite::sampled(env->view(), p_->cubeSampler, kGeneral),
                                                    DescriptorWrite::storageImage(irradiance->storageView(0)),
                                                    DescriptorWrite::storageBuffer(buf->handle()),
                                                    DescriptorWrite::storageBuffer(noLights->handle()),
                                                    DescriptorWrite::storageBuffer(noLights->handle())});
        ConvolvePush push{settings.irradianceSize,
                          table.count,
                          settings.rotatePerTexel ? 1u : 0u,
                          float(1.0 / table.weightSum),
                          0u,
                          0u,
                          0.0f,
                          0.0f};
        result.passes.push_back(runPass("irradiance", [&](VkCommandBuffer cmd) {
            gpu::imageBarrier(cmd, *irradiance, VK_IMAGE_LAYOUT_UNDEFINED, kGeneral);
            p_->convolve.bind(cmd, set, &push, sizeof push);
            p_->convolve.dispatch2D(cmd, push.faceSize, push.faceSize, 6);
        }));
    }

    // Pass 3: prefiltered GGX mips (mip 0, the mirror, was written with the residual above).
    for (std::uint32_t m = 1; m < plan.prefilteredMips; ++m) {
        double roughness = mipRoughness(m, plan.prefilteredMips);
        // Exact sums where the lobe is wide and the mip small enough for one to be cheap.
        std::uint32_t q =
            settings.prefilterMethod == PrefilterMethod::Hybrid && (size >> m) <= settings.maxExactOutputSize
                ? exactSourceSize(roughness, settings.maxExactSourceSize, size)
                : 0u;
        if (q) {
            result.passes.push_back(runExact(fmt::format("prefilter_mip{}", m), *residualEnv, q, *prefiltered, m, true,
                                             float(roughness * roughness), *lightBuf, bright.count(), nullptr));
            continue;
        }
        SampleTable table = ggxSamples(settings.prefilterSamples, roughness, size, plan.envMips, fis,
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
        // The bright texels go on the coarse cube too unless the lobe's horizon kink matters.
        const bool lightsCoarse = !coarse || ggxHorizonSlope(roughness * roughness) <= kMaxInterpolatedHorizonSlope;
        VkDescriptorSet set = p_->convolve.makeSet(
            {DescriptorWrite::sampled(residualEnv->view(), p_->cubeSampler, kGeneral),
             DescriptorWrite::storageImage(coarse ? coarse->storageView(0) : prefiltered->storageView(m)),
             DescriptorWrite::storageBuffer(buf->handle()), DescriptorWrite::storageBuffer(lightBuf->handle()),
             DescriptorWrite::storageBuffer(lightCones->handle())});
        ConvolvePush push{evalSize,
                          table.count,
                          settings.rotatePerTexel ? 1u : 0u,
                          float(1.0 / table.weightSum),
                          coarse ? 1u : 0u,
                          lightsCoarse ? bright.count() : 0u,
                          float(1.0 / (4.0 * w)),
                          float(roughness * roughness)};
        VkDescriptorSet interpolateSet = VK_NULL_HANDLE;
        if (coarse)
            interpolateSet = p_->interpolatePrefilter.makeSet(
                {DescriptorWrite::sampled(coarse->view(), p_->cubeSampler, kGeneral),
                 DescriptorWrite::storageImage(prefiltered->storageView(m)),
                 DescriptorWrite::storageBuffer(lightBuf->handle()), DescriptorWrite::storageBuffer(lightCones->handle())});
        result.passes.push_back(runPass(fmt::format("prefilter_mip{}", m), [&](VkCommandBuffer cmd) {
            if (coarse) gpu::imageBarrier(cmd, *coarse, VK_IMAGE_LAYOUT_UNDEFINED, kGeneral);
            p_->convolve.bind(cmd, set, &push, sizeof push);
            p_->convolve.dispatch2D(cmd, push.faceSize, push.faceSize, 6);
            if (!coarse) return;
            gpu::computeToComputeBarrier(cmd);
            InterpolatePrefilterPush ip{mipSize, lightsCoarse ? 0u : bright.count(), push.lightScale, push.alpha};
            p_->interpolatePrefilter.bind(cmd, interpolateSet, &ip, sizeof ip);
            p_->interpolatePrefilter.dispatch2D(cmd, mipSize, mipSize, 6);
        }));
    }
    // Products rest in SHADER_READ_ONLY_OPTIMAL: readback and the renderer expect it.
    device_->submitAndWait([&](VkCommandBuffer cmd) {
        for (const auto* t : {env.get(), irradiance.get(), prefiltered.get()})
            gpu::imageBarrier(cmd, *t, kGeneral, kReadOnly);
    });

    auto out = std::make_shared<Environment>();
    out->env_cube = env;
    out->irradiance = irradiance;
    out->prefiltered = prefiltered;
    out->prefiltered_mip_count = plan.prefilteredMips;
    out->brdf_lut = std::move(brdfLut);
    out->intensity = 1.0f;  // --intensity is baked into the radiance; LightProbe rescales at runtime
    result.environment = std::move(out);
    return result;
}

PassTiming Baker::buildMips(const gpu::Texture& cube, const std::string& name) {
    const std::uint32_t mips = cube.desc().mipCount, size = cube.desc().width;
    std::vector<VkDescriptorSet> sets;
    for (std::uint32_t m = 1; m < mips; ++m)
        sets.push_back(
            p_->downsample.makeSet({DescriptorWrite::sampled(cube.storageView(m - 1), p_->nearestSampler, kGeneral),
                                    DescriptorWrite::storageImage(cube.storageView(m))}));
    return runPass(name, [&](VkCommandBuffer cmd) {
        for (std::uint32_t m = 1; m < mips; ++m) {
            gpu::computeToComputeBarrier(cmd);
            DownsamplePush push{std::max(1u, size >> m)};
            p_->downsample.bind(cmd, sets[m - 1], &push, sizeof push);
            p_->downsample.dispatch2D(cmd, push.dstSize, push.dstSize, 6);
        }
        gpu::computeToComputeBarrier(cmd);
    });
}

std::vector<float> Baker::readbackLevel(const gpu::Texture& t, std::uint32_t mip, VkImageLayout layout) const {
    const auto& d = t.desc();
    if (d.format != VK_FORMAT_R32G32B32A32_SFLOAT) throw std::logic_error("readbackLevel reads RGBA32F textures");
    std::size_t texels = std::size_t(std::max(1u, d.width >> mip)) * std::max(1u, d.height >> mip) * d.layers();
    gpu::Buffer staging(device_, texels * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    device_->submitAndWait([&](VkCommandBuffer cmd) {
        gpu::imageBarrier(cmd, t, layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, int(mip));
        gpu::copyTextureToBuffer(cmd, t, mip, staging, 0);
        gpu::imageBarrier(cmd, t, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, layout, int(mip));
    });
    std::vector<float> out(texels * 4);
    std::memcpy(out.data(), staging.mapped(), out.size() * sizeof(float));
    return out;
}

PassTiming Baker::runExact(const std::string& name, const gpu::Texture& env, std::uint32_t srcSize,
                           const gpu::Texture& dst, std::uint32_t dstMip, bool ggx, float alpha,
                           const gpu::Buffer& lights, std::uint32_t lightCount,
                           const std::function<void(VkCommandBuffer)>& before) {
    // The source mip whose faces are srcSize texels wide.
    std::uint32_t srcMip = 0;
    while ((env.desc().width >> srcMip) > srcSize) ++srcMip;
    auto buf = tableBuffer(device_, cubeTexelTable(srcSize));
    auto cones = tableBuffer(device_, cubeTileCones(srcSize));
    VkDescriptorSet set = p_->convolveExact.makeSet(
        {DescriptorWrite::sampled(env.storageView(srcMip), p_->nearestSampler, kGeneral),
         DescriptorWrite::storageImage(dst.storageView(dstMip)), DescriptorWrite::storageBuffer(buf->handle()),
         DescriptorWrite::storageBuffer(cones->handle()), DescriptorWrite::storageBuffer(lights.handle())});
    ConvolveExactPush push{std::max(1u, dst.desc().width >> dstMip), srcSize, ggx ? 1u : 0u, alpha, lightCount};
    return runPass(name, [&](VkCommandBuffer cmd) {
        if (before) before(cmd);
        p_->convolveExact.bind(cmd, set, &push, sizeof push);
        p_->convolveExact.dispatch2D(cmd, push.faceSize, push.faceSize, 6);
    });
}

std::shared_ptr<const gpu::Texture> Baker::generateSky(const SkyParams& sky, std::uint32_t height, PassTiming* timing) {
    p_->sky.resetSets();
    const std::uint32_t width = 2 * height;
    auto tex =
        pool_->alloc2D(width, height, kWorkFormat, 1,
                       VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
    glm::dvec3 s = sky.sunDirection();
    glm::vec3 sun = sky.sunColor * sky.sunIntensity;
    // A disc a fraction of a pixel wide needs more subsamples to keep its energy.
    double pixelDeg = 180.0 / height;
    std::uint32_t n = std::clamp(static_cast<std::uint32_t>(std::ceil(4.0 * pixelDeg / sky.sunSize)), 4u, 16u);
    SkyPush push{width,
                 height,
                 n,
                 float(s.x),
                 float(s.y),
                 float(s.z),
                 float(std::cos(0.5 * sky.sunSize * std::numbers::pi / 180.0)),
                 sun.x,
                 sun.y,
                 sun.z,
                 sky.zenith.x,
                 sky.zenith.y,
                 sky.zenith.z,
                 sky.horizon.x,
                 sky.horizon.y,
                 sky.horizon.z,
                 sky.ground.x,
                 sky.ground.y,
                 sky.ground.z};
    VkDescriptorSet set = p_->sky.makeSet({DescriptorWrite::storageImage(tex->view())});
    PassTiming t = runPass("sky", [&](VkCommandBuffer cmd) {
        gpu::imageBarrier(cmd, *tex, VK_IMAGE_LAYOUT_UNDEFINED, kGeneral);
        p_->sky.bind(cmd, set, &push, sizeof push);
        p_->sky.dispatch2D(cmd, width, height, 1);
        gpu::imageBarrier(cmd, *tex, kGeneral, kReadOnly);
    });
    if (timing) *timing = t;
    return tex;
}

BakeResult Baker::bakeSky(const SkyParams& sky, const BakeSettings& settings,
                          std::shared_ptr<const gpu::Texture> brdfLut) {
    // The sky is generated at twice the cube's resolution along a meridian (height = 2 x cube),
    // the same ratio a loaded HDR gets by default.
    std::uint32_t cube = settings.cubeSize ? settings.cubeSize : 256;
    PassTiming skyTiming;
    auto latlong = generateSky(sky, 2 * cube, &skyTiming);
    BakeSettings s = settings;
    s.cubeSize = cube;
    BakeResult r = bakeTexture(std::move(latlong), s, std::move(brdfLut), "SkyLight(" + sky.canonical() + ")");
    r.passes.insert(r.passes.begin(), skyTiming);
    return r;
}

std::shared_ptr<const gpu::Texture> Baker::bakeBrdfLut(const BakeSettings& settings, PassTiming* timing) {
    p_->brdf.resetSets();
    const std::uint32_t size = settings.lutSize;
    auto scratch =
        pool_->alloc2D(size, size, kWorkFormat, 1,
                       VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
    std::vector<float> nodes;
    if (settings.lutMethod == LutMethod::Quadrature)
        for (auto [x, w] : gaussLegendre(settings.lutSamples)) nodes.insert(nodes.end(), {float(x), float(w)});
    auto buf = tableBuffer(device_, nodes);
    VkDescriptorSet set = p_->brdf.makeSet(
        {DescriptorWrite::storageImage(scratch->view()), DescriptorWrite::storageBuffer(buf->handle())});
    BrdfLutPush push{size, settings.lutSamples, settings.lutMethod == LutMethod::Quadrature ? 1u : 0u};
    PassTiming t = runPass("brdf_lut", [&](VkCommandBuffer cmd) {
        gpu::imageBarrier(cmd, *scratch, VK_IMAGE_LAYOUT_UNDEFINED, kGeneral);
        p_->brdf.bind(cmd, set, &push, sizeof push);
        p_->brdf.dispatch2D(cmd, size, size, 1);
        gpu::imageBarrier(cmd, *scratch, kGeneral, kReadOnly);
    });
    HostTexture host = readback(*scratch);
    std::vector<std::uint16_t> rg(std::size_t(size) * size * 2);
    for (std::size_t i = 0; i < std::size_t(size) * size; ++i) {
        rg[2 * i] = Imath::half(host.levels[0][4 * i]).bits();
        rg[2 * i + 1] = Imath::half(host.levels[0][4 * i + 1]).bits();
    }
    auto lut = uploadBrdfLut(rg, size);
    if (timing) *timing = t;
    return lut;
}

std::shared_ptr<const gpu::Texture> Baker::uploadBrdfLut(const std::vector<std::uint16_t>& rgHalf, std::uint32_t size) {
    auto lut =
        pool_->alloc2D(size, size, VK_FORMAT_R16G16_SFLOAT, 1,
                       VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
    gpu::Buffer staging(device_, rgHalf.size() * 2, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    std::memcpy(staging.mapped(), rgHalf.data(), rgHalf.size() * 2);
    device_->submitAndWait([&](VkCommandBuffer cmd) {
        gpu::imageBarrier(cmd, *lut, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
        gpu::copyBufferToTexture(cmd, staging, 0, *lut, 0);
        gpu::imageBarrier(cmd, *lut, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, kReadOnly);
    });
    return lut;
}

HostTexture Baker::readback(const gpu::Texture& t) const {
    const auto& d = t.desc();
    const std::uint32_t texelBytes = gpu::formatTexelBytes(d.format);
    HostTexture h;
    h.width = d.width;
    h.height = d.height;
    h.faces = d.layers();
    h.mips = d.mipCount;
    h.channels = d.format == VK_FORMAT_R16G16_SFLOAT ? 2 : 4;
    if (d.format != VK_FORMAT_R32G32B32A32_SFLOAT && d.format != VK_FORMAT_R16G16_SFLOAT)
        throw std::logic_error("readback supports RGBA32F and RG16F textures");
    std::vector<VkDeviceSize> offsets;
    VkDeviceSize total = 0;
    for (std::uint32_t m = 0; m < d.mipCount; ++m) {
        offsets.push_back(total);
        total += VkDeviceSize(std::max(1u, d.width >> m)) * std::max(1u, d.height >> m) * h.faces * texelBytes;
    }
    gpu::Buffer staging(device_, total, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    device_->submitAndWait([&](VkCommandBuffer cmd) {
        gpu::imageBarrier(cmd, t, kReadOnly, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
        for (std::uint32_t m = 0; m < d.mipCount; ++m) gpu::copyTextureToBuffer(cmd, t, m, staging, offsets[m]);
        gpu::imageBarrier(cmd, t, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kReadOnly);
    });
    for (std::uint32_t m = 0; m < d.mipCount; ++m) {
        std::size_t texels = std::size_t(std::max(1u, d.width >> m)) * std::max(1u, d.height >> m) * h.faces;
        std::vector<float> level(texels * h.channels);
        const auto* src = static_cast<const std::uint8_t*>(staging.mapped()) + offsets[m];
        if (texelBytes == 16) {
            std::memcpy(level.data(), src, level.size() * sizeof(float));
        } else {
            const auto* halves = reinterpret_cast<const std::uint16_t*>(src);
            for (std::size_t i = 0; i < level.size(); ++i) {
                Imath::half hv;
                hv.setBits(halves[i]);
                level[i] = float(hv);
            }
        }
        h.levels.push_back(std::move(level));
    }
    return h;
}

}  // namespace heliograph::bake
