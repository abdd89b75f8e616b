// Descriptor-set layouts and graphics pipelines of the renderer. Every PBR pipeline shares one
// pipeline layout of exactly four sets (0 frame, 1 draw, 2 lights, 3 material + shadow + IBL),
// so sets bound once stay bound across pipeline switches; the shadow pass has no sets at all, and
// its alpha-masked variant one (a material set at set 0, for the cutout texture).
#pragma once

#include <map>
#include <memory>
#include <vector>

#include "pipeline/gpu/device.h"

namespace heliograph::render {

inline constexpr VkFormat kColorFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
inline constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
// The visibility buffer's per-sample triangle ids (visibility.frag says why a float format).
inline constexpr VkFormat kVisibilityFormat = VK_FORMAT_R32_SFLOAT;

class RenderPipelines {
public:
    explicit RenderPipelines(std::shared_ptr<const gpu::Device> device);
    ~RenderPipelines();
    RenderPipelines(const RenderPipelines&) = delete;
    RenderPipelines& operator=(const RenderPipelines&) = delete;

    // Drops the colour pipelines when the sample count changes (they are rebuilt on demand).
    void ensureSamples(VkSampleCountFlagBits samples);
    // The PBR pipeline for opaque or blended draws reading `features` (FEATURE_* bits of
    // render_interface.h), built on first use (a few ms on lavapipe) and kept.
    VkPipeline color(bool blended, int features);
    // The visibility pass's pipeline for opaque or alpha-masked draws (masked ones read the
    // attributes `features` names for the cutout), built on first use like color().
    VkPipeline visibility(bool masked, int features);
    // The visibility buffer's shading pass (compute) for the current sample count, for a
    // material whose draws read `features`.
    VkPipeline visibilityShade(int features);

    VkDescriptorSetLayout frameLayout = VK_NULL_HANDLE, drawLayout = VK_NULL_HANDLE, lightsLayout = VK_NULL_HANDLE,
                          materialLayout = VK_NULL_HANDLE;
    VkPipelineLayout pbrLayout = VK_NULL_HANDLE, shadowLayout = VK_NULL_HANDLE, shadowMaskedLayout = VK_NULL_HANDLE;
    VkPipeline background = VK_NULL_HANDLE, shadow = VK_NULL_HANDLE, shadowMasked = VK_NULL_HANDLE;
    // The visibility buffer's shading pass (compute): sets 0 frame, 1 visibilityLayout, 2 lights,
    // 3 material, and a VisShadePush.
    VkDescriptorSetLayout visibilityLayout = VK_NULL_HANDLE;
    VkPipelineLayout visibilityShadeLayout = VK_NULL_HANDLE;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;

    // Set counts of every pipeline layout built, for the at-most-4 check.
    const std::vector<std::uint32_t>& layoutSetCounts() const { return setCounts_; }

private:
    VkShaderModule module(const char* name);
    void destroyColorPipelines();
    VkPipeline buildColor(bool blended, bool backgroundPass, int features);
    VkPipeline buildShadow(bool masked);
    VkPipeline buildVisibility(bool masked, int features);
    VkPipeline buildVisibilityShade(int features);

    std::shared_ptr<const gpu::Device> device_;
    std::vector<VkShaderModule> modules_;
    std::vector<std::uint32_t> setCounts_;
    std::map<int, VkPipeline> color_;       // key: features * 2 + blended
    std::map<int, VkPipeline> visibility_;  // key: features * 2 + masked
    std::map<int, VkPipeline> visibilityShade_;  // key: features
    VkShaderModule pbrVert_{}, pbrFrag_{}, bgVert_{}, bgFrag_{}, shadowVert_{}, shadowMaskedVert_{},
        shadowMaskedFrag_{}, visibilityVert_{}, visibilityFrag_{}, visibilityMaskedFrag_{}, visibilityShadeMs_{},
        visibilityShade1x_{};
};

}  // namespace heliograph::render
