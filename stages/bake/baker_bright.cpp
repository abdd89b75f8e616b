// The bright-texel split: the brightest texels are taken out of a residual cube and summed
// exactly by every convolution (light_extraction.h): small bright sources are what sampling turns
// into noise and what a coarse exact sum puts in the wrong place. Only the small light mip comes
// back to the host; one submission writes the residual's mip 0 and the mirror mip 0 of the
// products (split_bright.comp) and each bright texel's centroid and footprint (bright_moments.comp).
#include <chrono>
#include <cmath>
#include <cstring>
#include <numbers>

#include "stages/bake/baker_internal.h"
#include "stages/bake/sample_tables.h"

namespace heliograph::bake {

using gpu::DescriptorWrite;

namespace {

// The widest a bright texel's cone can grow once bright_moments.comp moves its direction to the
// centroid of its block (at most the texel's half-diagonal) and its cells spread over the whole
// block: twice the half-diagonal of the largest texel of the light mip.
double brightTexelSpread(std::uint32_t lightSize) { return 2.0 * std::atan(std::sqrt(2.0) / lightSize); }

}  // namespace

std::vector<glm::vec3> brightestDirections(const BrightTexels& bright, std::size_t count) {
    std::vector<std::pair<double, std::size_t>> power;
    for (std::size_t j = 0; j < bright.count(); ++j) {
        const float* t = &bright.table[8 * j];
        power.push_back({-(0.2126 * t[4] + 0.7152 * t[5] + 0.0722 * t[6]) * t[3], j});
    }
    std::sort(power.begin(), power.end());
    std::vector<glm::vec3> out;
    for (std::size_t k = 0; k < std::min(count, power.size()); ++k) {
        const float* t = &bright.table[8 * power[k].second];
        out.push_back({t[0], t[1], t[2]});
    }
    return out;
}

Baker::Residual Baker::splitBrightTexels(const std::shared_ptr<const gpu::Texture>& env, const gpu::Texture& equirect,
                                         const gpu::Texture& prefiltered, const BakeSettings& settings,
                                         std::vector<PassTiming>& passes) {
    const std::uint32_t size = env->desc().width;
    Residual r;
    r.env = env;
    double extractMs = 0.0;  // host side: the light mip's readback and the selection
    if (settings.maxLightTexels > 0) {
        auto start = std::chrono::steady_clock::now();
        std::uint32_t lightSize = std::min(settings.lightSourceSize, size), lightMip = 0;
        while ((size >> lightMip) > lightSize) ++lightMip;
        r.bright = extractBrightTexels(readbackLevel(*env, lightMip, kGeneral), lightSize, settings.maxLightTexels,
                                       settings.lightThreshold);
        if (r.bright.count()) r.env = pool_->allocCubemap(size, kWorkFormat, env->desc().mipCount, kCubeUsage);
        extractMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    }
    const bool split = r.env != env;
    r.lights = tableBuffer(device_, r.bright.table);
    // 1e-5 rad on top: the float directions the shader tests against, not the double ones.
    r.cones = tableBuffer(device_, directionCones(r.bright.table, 8,
                                                  1e-5 + (split ? brightTexelSpread(r.bright.size) : 0.0)));
    auto mask = tableBuffer(device_, split ? extractionMask(r.bright) : std::vector<std::uint32_t>{});
    auto indices = tableBuffer(device_, r.bright.indices);
    r.cells = std::make_unique<gpu::Buffer>(device_, std::max<VkDeviceSize>(16, VkDeviceSize(r.bright.count()) * kLightCellStride * 32),
                                            VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    VkDescriptorSet set = p_->splitBright.makeSet(
        {DescriptorWrite::sampled(env->storageView(0), p_->nearestSampler, kGeneral),
         DescriptorWrite::storageImage(prefiltered.storageView(0)),
         DescriptorWrite::storageImage(split ? r.env->storageView(0) : prefiltered.storageView(0)),
         DescriptorWrite::storageBuffer(mask->handle()), DescriptorWrite::sampled(equirect.view(), p_->nearestSampler)});
    VkDescriptorSet momentsSet = VK_NULL_HANDLE;
    if (split)
        momentsSet = p_->brightMoments.makeSet({DescriptorWrite::sampled(equirect.view(), p_->nearestSampler),
                                                DescriptorWrite::storageBuffer(r.lights->handle()),
                                                DescriptorWrite::storageBuffer(indices->handle()),
                                                DescriptorWrite::storageBuffer(r.cells->handle())});
    // 8 x 8 taps a mip-0 texel: the cube is about as fine as the source (height / 2), so each
    // source pixel is met by ~64 taps. With 4 x 4 the taps' aliasing against the pixel grid
    // moved a thin visible cap of a 1e6 sun by ~2 % at texels that see it at their horizon.
    const double angle = settings.rotateDegrees * std::numbers::pi / 180.0;
    BrightMomentsPush moments{.faceSize = size,
                              .lightSize = r.bright.size,
                              .taps = 8,
                              .intensity = settings.intensity,
                              .rotationCos = float(std::cos(angle)),
                              .rotationSin = float(std::sin(angle))};
    SplitBrightPush push{.faceSize = size,
                         .maskSize = split ? r.bright.size : 0u,
                         .taps = 4,
                         .intensity = moments.intensity,
                         .rotationCos = moments.rotationCos,
                         .rotationSin = moments.rotationSin};
    passes.push_back(runPass("prefilter_mip0", [&](VkCommandBuffer cmd) {
        gpu::imageBarrier(cmd, prefiltered, VK_IMAGE_LAYOUT_UNDEFINED, kGeneral);
        if (split) gpu::imageBarrier(cmd, *r.env, VK_IMAGE_LAYOUT_UNDEFINED, kGeneral);
        p_->splitBright.bind(cmd, set, &push, sizeof push);
        p_->splitBright.dispatch2D(cmd, size, size, 6);
        if (!split) return;
        p_->brightMoments.bind(cmd, momentsSet, &moments, sizeof moments);
        vkCmdDispatch(cmd, r.bright.count(), 1, 1);
    }));
    if (split) {
        // The centroids and footprints back on the host (a few KiB of host-visible memory), for
        // the error estimate's probes at the brightest sources' horizons.
        std::memcpy(r.bright.table.data(), r.lights->mapped(), r.bright.table.size() * sizeof(float));
        PassTiming mips = buildMips(*r.env, "bright_texel_extraction");
        mips.wallMs += extractMs;
        passes.push_back(mips);
    }
    return r;
}

}  // namespace heliograph::bake
