// The bake's order of passes and its transfers; the passes themselves live in baker_*.cpp
// (baker_internal.h says which).
#include "stages/bake/baker.h"

#include <Imath/half.h>
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <numbers>

#include "pipeline/core/error.h"
#include "pipeline/gpu/vk_check.h"
#include "stages/bake/baker_internal.h"

namespace heliograph::bake {

using gpu::DescriptorWrite;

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
    for (gpu::ComputePipeline* p : {&p_->equirect, &p_->downsample, &p_->splitBright, &p_->brightMoments, &p_->convolve,
                                    &p_->interpolatePrefilter, &p_->convolveExact})
        p->resetSets();
    const std::uint32_t size = plan.cubeSize;

    // Pass 1: equirect -> cube mip 0.
    auto env = pool_->allocCubemap(size, kWorkFormat, plan.envMips, kCubeUsage);
    {
        const double angle = settings.rotateDegrees * std::numbers::pi / 180.0;
        EquirectToCubePush push{.faceSize = size,
                                .subsamples = plan.subsamples,
                                .intensity = settings.intensity,
                                .rotationCos = float(std::cos(angle)),
                                .rotationSin = float(std::sin(angle))};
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

    // Mip 0 of the prefiltered cube (the mirror) is written with the residual.
    auto prefiltered = pool_->allocCubemap(size, kWorkFormat, plan.prefilteredMips, kCubeUsage);
    Residual residual = splitBrightTexels(env, *equirect, *prefiltered, settings, result.passes);
    result.brightTexels = residual.bright.count();
    result.brightEnergyFraction = residual.bright.energyFraction;
    result.brightestDirections = brightestDirections(residual.bright, kBrightestReported);

    auto irradiance = bakeIrradiance(*env, residual, settings, plan, result.passes);
    bakePrefiltered(*prefiltered, residual, settings, plan, result.passes);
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

HostTexture Baker::readback(const gpu::Texture& t, std::uint32_t firstMip) const {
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
        if (m >= firstMip)
            total += VkDeviceSize(std::max(1u, d.width >> m)) * std::max(1u, d.height >> m) * h.faces * texelBytes;
    }
    gpu::Buffer staging(device_, total, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    device_->submitAndWait([&](VkCommandBuffer cmd) {
        gpu::imageBarrier(cmd, t, kReadOnly, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
        for (std::uint32_t m = firstMip; m < d.mipCount; ++m) gpu::copyTextureToBuffer(cmd, t, m, staging, offsets[m]);
        gpu::imageBarrier(cmd, t, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kReadOnly);
    });
    for (std::uint32_t m = 0; m < d.mipCount; ++m) {
        if (m < firstMip) {
            h.levels.emplace_back();
            continue;
        }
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
