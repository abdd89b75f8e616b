// Pass 4, the BRDF LUT (independent of the scene), and the SkyLight: the procedural sky's
// lat-long, generated on the device and baked like a loaded HDR.
#include <Imath/half.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#include "stages/bake/baker_internal.h"
#include "stages/bake/sample_tables.h"

namespace heliograph::bake {

using gpu::DescriptorWrite;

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
    SkyPush push{.width = width,
                 .height = height,
                 .subsamples = n,
                 .sunX = float(s.x),
                 .sunY = float(s.y),
                 .sunZ = float(s.z),
                 .sunCosRadius = float(std::cos(0.5 * sky.sunSize * std::numbers::pi / 180.0)),
                 .sunR = sun.x,
                 .sunG = sun.y,
                 .sunB = sun.z,
                 .zenithR = sky.zenith.x,
                 .zenithG = sky.zenith.y,
                 .zenithB = sky.zenith.z,
                 .horizonR = sky.horizon.x,
                 .horizonG = sky.horizon.y,
                 .horizonB = sky.horizon.z,
                 .groundR = sky.ground.x,
                 .groundG = sky.ground.y,
                 .groundB = sky.ground.z};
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
    if (settings.lutMethod == LutMethod::Quadrature) {
        // The rules brdf_lut.comp's quadrature reads: n points (phi), then 3n/8 and n - 3n/8 (xi).
        const std::uint32_t n = settings.lutSamples, n1 = std::max(1u, 3 * n / 8);
        for (std::uint32_t m : {n, n1, n - n1})
            for (auto [x, w] : gaussLegendre(m)) nodes.insert(nodes.end(), {float(x), float(w)});
    }
    auto buf = tableBuffer(device_, nodes);
    VkDescriptorSet set = p_->brdf.makeSet(
        {DescriptorWrite::storageImage(scratch->view()), DescriptorWrite::storageBuffer(buf->handle())});
    BrdfLutPush push{.size = size,
                     .sampleCount = settings.lutSamples,
                     .method = settings.lutMethod == LutMethod::Quadrature ? 1u : 0u};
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

}  // namespace heliograph::bake
