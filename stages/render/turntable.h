// RenderScene: PBR turntables of the neutral scene model on Vulkan (dynamic rendering, MSAA,
// one shadow map for the key directional light, image-based lighting exactly as the seed writes
// it). The renderer refines and uploads a scene once (setScene) and then renders any frame of the
// turntable (renderFrame); frame i of n turns by 360 i / n about the stage's up axis, so frame n
// is frame 0 and the loop is seamless. This is the header a caller needs; the rest of
// stages/render is the renderer's own (one concern a file: render_device, scene_upload,
// draw_list, material_sets, shadow_pass, main_pass, visibility_pass, frame_targets, frame_loop).
//
// Lighting decisions (documented here once):
//  - keyLight: when the scene has no direct lights of its own (DistantLight, SphereLight, glTF
//    punctual), a key directional light is added: from the upper left of the framing camera
//    (azimuth 45 degrees left, elevation 50 degrees), fixed in the world, irradiance
//    keyLightIntensity. It is the light the shadow map follows. When the scene has distant
//    lights the brightest one is the key (shadowed) light instead and none is added.
//  - DistantLight with an angle (USD) emits radiance intensity*2^exposure*color over its disc:
//    irradiance = radiance * pi * sin^2(angle / 2). An angle of 0 (glTF directional) means the
//    value is already an irradiance (lux). SphereLight: intensity = radiance * pi * radius^2,
//    falling off with 1/d^2; glTF point/spot lights use their intensity directly.
//  - Energy compensation (default on): rough metals no longer lose up to 69 % of their
//    reflection to the single-scattering GGX lobe; a white furnace returns L at every roughness.
//    Off (--shading seed), the IBL is the seed's split sum term for term.
//  - No environment: a constant ambient colour times the base colour (the old behaviour; these
//    images do not depend on any IBL code and are golden-tested byte for byte).
//  - Vertex colours enter the base colour as the bound material says (scene::Material::
//    vertexColor: glTF's COLOR_0, a USD primvar reader on the base colour); a mesh with no material bound
//    shows them as its colour (USD's displayColor fallback).
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "formats/scene.h"
#include "pipeline/gpu/device.h"
#include "pipeline/gpu/texture_pool.h"
#include "stages/environment/environment.h"

namespace heliograph::render {

struct RenderSettings {
    std::uint32_t width = 1024, height = 1024, frames = 36;
    std::string camera;  // scene camera name (path); empty: the only camera, else framed from bounds
    enum class Spin { Camera, Object, Environment } spin = Spin::Object;
    enum class Background { Environment, Color, Transparent } background = Background::Environment;
    glm::vec3 backgroundColor{0.18f};
    enum class Tonemap { Neutral, Aces, None } tonemap = Tonemap::Neutral;
    float exposure = 0.0f;   // EV applied before tone mapping
    std::uint32_t msaa = 4;  // 1, 4 or 8; clamped to what the device supports
    int complexity = 0;      // refinement level (subdivide::complexityLevel)
    bool keyLight = true;    // see the header comment
    bool shadows = true;
    glm::vec3 ambient{0.03f};  // constant ambient radiance without an environment
    // Added fields.
    float keyLightIntensity = 3.0f;       // irradiance of the added key light
    glm::mat3 environmentRotation{1.0f};  // environment's own frame -> world (the dome's transform)
    glm::vec3 environmentTint{1.0f};      // multiplies Environment::intensity (the dome's colour)
    std::uint32_t shadowMapSize = 0;      // 0: 2 x the larger image side, within 512..2048
    // Multiple-scattering energy compensation (Fdez-Aguera 2019 for IBL, Filament's for direct
    // lights) on top of the seed's split sum; false renders the seed's IBL term for term.
    bool energyCompensation = true;
    // Shadow casters from the coarsest refinement within a quarter shadow texel of the rendered
    // surface (shadow_casters.h); false: the rendered mesh itself.
    bool coarseShadowCasters = true;
    // The main pass through a visibility buffer (visibility_pass.h) where the scene and device
    // allow it; false: the forward pass always. Both give the same image to rounding.
    bool visibilityBuffer = true;
};

struct RenderedFrame {
    std::uint32_t index = 0, width = 0, height = 0;
    std::vector<std::uint8_t> srgba8;  // tone mapped, sRGB-encoded, straight alpha, row 0 = top
    std::vector<float> linearRgba;     // the linear target (premultiplied alpha), row 0 = top;
                                       // empty unless renderFrame was asked to keep it
    double gpuMs = 0, wallMs = 0;
};

// What a scene needs from the rest of the pipeline, so the planner can leave out work.
struct RenderPlan {
    bool textures = false;               // some drawn material references a texture
    bool normalMaps = false;             // ... a normal map (meshes are refined with tangents)
    bool directLights = false;           // the light loop has at least one light
    bool shadowPass = false;             // a key directional light casts a shadow map
    bool irradiance = false;             // some material is not fully metallic: the irradiance cube is read
    bool prefiltered = true;             // specular IBL is read by every material
    bool environmentBackground = false;  // the background samples env_cube
    bool blending = false;               // some material is alpha-blended
    std::size_t meshes = 0;              // Scene::meshes that are drawn (refined and uploaded)
    std::size_t draws = 0;               // instance x material range draws per frame
};
RenderPlan needs(const scene::Scene& scene, const RenderSettings& settings);

// How the main pass shades: through the visibility buffer (visibility_pass.h), or forward.
enum class MainPass { Visibility, Forward };
struct MainPassChoice {
    MainPass pass = MainPass::Visibility;
    std::string forwardReason;  // Forward: why the visibility buffer cannot render the scene
};
// "visibility", or "forward (why)": what render --json reports as main_pass.
std::string describe(const MainPassChoice& choice);

struct RenderDevice;
struct PreparedScene;
struct FrameTargets;

// The renderer of one device: what it keeps across scenes (pipelines, samplers, decoded
// textures), the scene last set, and the targets of the last frame's size.
class TurntableRenderer {
public:
    TurntableRenderer(std::shared_ptr<const gpu::Device> device, std::shared_ptr<gpu::TexturePool> pool);
    ~TurntableRenderer();
    TurntableRenderer(const TurntableRenderer&) = delete;
    TurntableRenderer& operator=(const TurntableRenderer&) = delete;

    // Refines every drawn mesh at settings.complexity, uploads meshes and decodes textures (a
    // missing or unreadable texture falls back to its factor with a warning). InputError for a
    // --camera that names no camera.
    void setScene(const scene::Scene& scene, const RenderSettings& settings);
    // Renders turntable frame `index` of settings.frames. env may be null: constant ambient.
    // keepLinear false leaves RenderedFrame::linearRgba empty (16 bytes a pixel not read back).
    RenderedFrame renderFrame(std::uint32_t index, const RenderSettings& settings, const EnvironmentPtr& env,
                              bool keepLinear = true);

    // Warnings collected by setScene (missing textures, unsupported features, clamped MSAA).
    const std::vector<std::string>& warnings() const;
    // The descriptor-set counts of every pipeline layout the renderer built (each must be <= 4).
    std::vector<std::uint32_t> pipelineLayoutSetCounts() const;
    // MSAA sample count actually used for `requested` on this device.
    std::uint32_t effectiveMsaa(std::uint32_t requested) const;
    // The main pass frames of the current scene render with at settings.msaa.
    MainPassChoice mainPass(const RenderSettings& settings) const;

private:
    std::unique_ptr<RenderDevice> device_;
    std::unique_ptr<PreparedScene> scene_;
    std::unique_ptr<FrameTargets> targets_;
};

// Frames laid out left to right, top to bottom, each scaled to thumbWidth (box filter); RGBA8.
// The sheet is columns * thumbWidth wide and contactSheetHeight(...) tall.
std::vector<std::uint8_t> contactSheet(const std::vector<RenderedFrame>& frames, std::uint32_t columns,
                                       std::uint32_t thumbWidth);
std::uint32_t contactSheetHeight(const std::vector<RenderedFrame>& frames, std::uint32_t columns,
                                 std::uint32_t thumbWidth);

}  // namespace heliograph::render
