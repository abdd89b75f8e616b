// The four bake passes of the seed as Vulkan compute dispatches:
//   1. equirect -> cube (supersampled), then the cube's mip chain (solid-angle weighted);
//   2. irradiance cube (cosine convolution, stored as E / pi);
//   3. prefiltered GGX cube, mip i = roughness i/(n-1), mip 0 = the environment itself;
//   4. BRDF LUT (scale, bias) over (NdotV, roughness), RG16F; independent of the scene.
// One Baker per device holds the pipelines; each pass is its own submission so per-pass wall time
// and GPU time (timestamps) are both measured.
#pragma once

#include "pipeline/gpu/buffer.h"
#include "pipeline/gpu/compute.h"
#include "pipeline/gpu/device.h"
#include "pipeline/gpu/texture_pool.h"
#include "stages/bake/bake_settings.h"
#include "stages/bake/sky_params.h"
#include "stages/environment/environment.h"

#include <glm/glm.hpp>

#include <memory>
#include <string>
#include <vector>

namespace heliograph::bake {

struct PassTiming {
    std::string name;
    double gpuMs = 0.0;
    double wallMs = 0.0;
};

struct BakeResult {
    EnvironmentPtr environment;
    BakePlan plan;
    std::vector<PassTiming> passes;
    std::shared_ptr<const gpu::Texture> source;  // the lat-long baked (2D RGBA32F), for error estimates
    std::uint32_t brightTexels = 0;     // texels summed exactly in the sampled mips
    double brightEnergyFraction = 0.0;  // the share of the environment's power they carry
    // The centroids of the most powerful bright texels (at most kBrightestReported), most
    // powerful first: the error estimate probes the texels whose horizon passes through them.
    std::vector<glm::vec3> brightestDirections;
};

inline constexpr std::size_t kBrightestReported = 4;

// A float RGBA (or RG) copy of a texture's texels in KTX2 order: per mip, faces consecutively.
struct HostTexture {
    std::uint32_t width = 0, height = 0, faces = 1, mips = 1, channels = 4;
    std::vector<std::vector<float>> levels;
    std::uint32_t mipSize(std::uint32_t mip) const { return std::max(1u, width >> mip); }
    const float* texel(std::uint32_t mip, std::uint32_t face, std::uint32_t x, std::uint32_t y) const {
        std::uint32_t s = mipSize(mip);
        return levels[mip].data() + ((std::size_t(face) * s + y) * s + x) * channels;
    }
};

class Baker {
public:
    Baker(std::shared_ptr<const gpu::Device> device, std::shared_ptr<gpu::TexturePool> pool);
    ~Baker();

    // LoadEnvironment: a lat-long RGBA float image (row 0 = top) baked into an Environment.
    // `sourceName` names the input in errors (e.g. a refusal over the GPU memory budget).
    BakeResult bakeLatLong(const float* rgba, std::uint32_t width, std::uint32_t height, const BakeSettings& settings,
                           std::shared_ptr<const gpu::Texture> brdfLut, const std::string& sourceName);
    // IblEnvironment: an equirect texture another stage produced (RGBA32F, sampled).
    BakeResult bakeTexture(std::shared_ptr<const gpu::Texture> equirect, const BakeSettings& settings,
                           std::shared_ptr<const gpu::Texture> brdfLut, const std::string& sourceName);
    // SkyLight: generates the procedural sky as a lat-long texture, then bakes it.
    BakeResult bakeSky(const SkyParams& sky, const BakeSettings& settings, std::shared_ptr<const gpu::Texture> brdfLut);
    // The sky's lat-long texture alone (width = 2 x height).
    std::shared_ptr<const gpu::Texture> generateSky(const SkyParams& sky, std::uint32_t height, PassTiming* timing);

    // Pass 4 on its own, RG16F. `timing` receives the pass time when non-null.
    std::shared_ptr<const gpu::Texture> bakeBrdfLut(const BakeSettings& settings, PassTiming* timing);
    // Uploads an RG16F LUT read from the cache (size x size texels, 2 halves each).
    std::shared_ptr<const gpu::Texture> uploadBrdfLut(const std::vector<std::uint16_t>& rgHalf, std::uint32_t size);

    // Copies a texture back to the host as floats (RGBA32F and RG16F textures); mips below
    // `firstMip` are left empty (the error estimate reads no mip 0, three quarters of a cube).
    HostTexture readback(const gpu::Texture& texture, std::uint32_t firstMip = 0) const;
    // Uploads a lat-long RGBA float image as a sampled RGBA32F texture.
    std::shared_ptr<const gpu::Texture> uploadLatLong(const float* rgba, std::uint32_t width, std::uint32_t height);

    const gpu::Device& device() const { return *device_; }
    gpu::TexturePool& pool() const { return *pool_; }

private:
    struct Pipelines;
    struct Residual;
    // The bright texels out of env into a residual cube, and the mirror mip 0 of `prefiltered`.
    // The bright texels' cells are read from `equirect`, the source env was resampled from.
    Residual splitBrightTexels(const std::shared_ptr<const gpu::Texture>& env, const gpu::Texture& equirect,
                               const gpu::Texture& prefiltered, const BakeSettings& settings,
                               std::vector<PassTiming>& passes);
    std::shared_ptr<const gpu::Texture> bakeIrradiance(const gpu::Texture& env, const Residual& residual,
                                                       const BakeSettings& settings, const BakePlan& plan,
                                                       std::vector<PassTiming>& passes);
    void bakePrefiltered(const gpu::Texture& prefiltered, const Residual& residual, const BakeSettings& settings,
                         const BakePlan& plan, std::vector<PassTiming>& passes);
    PassTiming runSampledPrefilter(const std::string& name, const gpu::Texture& prefiltered, std::uint32_t mip,
                                   double roughness, const Residual& residual, const BakeSettings& settings,
                                   const BakePlan& plan);
    PassTiming runPass(const std::string& name, const std::function<void(VkCommandBuffer)>& record);
    // Rebuilds mips 1.. of a cube from its mip 0 (solid-angle weighted), in GENERAL layout.
    PassTiming buildMips(const gpu::Texture& cube, const std::string& name);
    // One level of an RGBA32F texture currently in `layout`, as floats.
    std::vector<float> readbackLevel(const gpu::Texture& t, std::uint32_t mip, VkImageLayout layout) const;
    // One exact-summation pass (convolve_exact.comp) from env's srcSize mip into dst's dstMip.
    PassTiming runExact(const std::string& name, const gpu::Texture& env, std::uint32_t srcSize, const gpu::Texture& dst,
                        std::uint32_t dstMip, bool ggx, float alpha, const Residual& residual,
                        const std::function<void(VkCommandBuffer)>& before);

    std::shared_ptr<const gpu::Device> device_;
    std::shared_ptr<gpu::TexturePool> pool_;
    std::unique_ptr<Pipelines> p_;
};

}  // namespace heliograph::bake
