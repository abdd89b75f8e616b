// Uniform blocks shared by the renderer's C++ and GLSL, so the two layouts cannot drift.
// Only vec4, ivec4 and mat4 members (and arrays of them): std140 then equals the C++ layout with
// glm's types, 16-byte aligned, no padding rules to remember.
//
// Descriptor sets (at most 4, the portable minimum; the seed's packing):
//   set 0 frame     binding 0 FrameUniforms
//   set 1 draw      binding 0 DrawUniforms (dynamic offset: one slot per draw)
//   set 2 lights    binding 0 LightUniforms
//   set 3 material  bindings 0..5 material textures, 6 shadow map, 7 env cube, 8 irradiance,
//                   9 prefiltered, 10 BRDF LUT, 11 MaterialUniforms
#ifndef HELIOGRAPH_RENDER_INTERFACE_H
#define HELIOGRAPH_RENDER_INTERFACE_H

#define RENDER_MAX_LIGHTS 16
#define RENDER_TEXTURE_COUNT 6

// Material texture slots (binding = slot) and their bits in MaterialUniforms::textures.x.
#define TEX_BASE_COLOR 0
#define TEX_METALLIC 1
#define TEX_ROUGHNESS 2
#define TEX_NORMAL 3
#define TEX_OCCLUSION 4
#define TEX_EMISSIVE 5
#define BINDING_SHADOW_MAP 6
#define BINDING_ENV_CUBE 7
#define BINDING_IRRADIANCE 8
#define BINDING_PREFILTERED 9
#define BINDING_BRDF_LUT 10
#define BINDING_MATERIAL 11

#define LIGHT_DISTANT 0
#define LIGHT_POINT 1
#define LIGHT_SPOT 2

// Bits of the PBR pipelines' specialization constant 0: the vertex attributes a draw reads.
// A pipeline built without a feature neither writes nor reads its varyings, and lavapipe sets
// up plane equations per varying per triangle, so dense meshes without textures, normal maps or
// vertex colours rasterize ~20 % faster (measured on the 590k-triangle benchmark torus).
#define FEATURE_UV 1       // some material texture is sampled
#define FEATURE_TANGENT 2  // a normal map is sampled
#define FEATURE_COLOR 4    // vertex colours multiply or replace the base colour
#define FEATURE_ALL 7

#define BACKGROUND_ENVIRONMENT 0
#define BACKGROUND_COLOR 1
#define BACKGROUND_TRANSPARENT 2

#ifdef __cplusplus
#include <glm/glm.hpp>
namespace heliograph::render::gpu_layout {
using vec4 = glm::vec4;
using ivec4 = glm::ivec4;
using mat4 = glm::mat4;
#endif

struct FrameUniforms {
    mat4 viewProj;
    mat4 invViewProj;     // clip -> world, for the background's view directions
    mat4 shadowViewProj;  // world -> shadow map clip space
    mat4 envFromWorld;    // rotation: a world direction -> the environment's own direction
    vec4 cameraPos;       // xyz: world position of the eye
    vec4 ambient;         // rgb: constant ambient radiance when no environment is bound
    vec4 envScale;        // rgb: Environment::intensity x tint (the dome light's colour)
    vec4 ibl;             // x: 1 when an environment is bound, y: prefiltered mip count,
                          // z: 1 when the shadow map is valid, w: background mode
    vec4 shadow;          // x: 1 / shadow map size, y: depth bias (shadow clip z),
                          // z: normal offset (world units), w: PCF radius in texels
    vec4 backgroundColor; // rgba: flat background (linear)
    vec4 shading;         // x: 1 = multiple-scattering energy compensation (Fdez-Aguera 2019)
};

struct DrawUniforms {
    mat4 model;
    mat4 normalMatrix;  // inverse transpose of model's upper 3x3
    vec4 flags;         // x: 1 multiply base colour by vertex colour, 2 replace it; y: double-sided;
                        // z: 1 = the transform mirrors (clockwise front faces)
    ivec4 ids;          // visibility buffer: x first triangle id of the draw, y its first index and
                        // z its first vertex in the shared buffers, w its material
};

struct LightData {
    vec4 position;  // xyz: world position (point, spot) or unit direction to the light
                    // (distant); w: LIGHT_* type
    vec4 color;     // rgb: irradiance at normal incidence (distant) or intensity in W/sr-like
                    // units (point, spot: irradiance = color / d^2); w: range (0 = infinite)
    vec4 spot;      // xyz: the direction the light shines along (spot), w: unused
    vec4 params;    // x, y: spot cone scale and offset (glTF's form); z: 1 = shadowed by the map
                    // w: area light size: sphere radius (point) or sin(angular radius) (distant)
};

struct LightUniforms {
    ivec4 count;  // x: lights in use
    LightData lights[RENDER_MAX_LIGHTS];
};

struct MaterialUniforms {
    vec4 baseColorFactor;
    vec4 emissive;   // rgb: emissive factor x strength
    vec4 params;     // x: metallic, y: roughness, z: normal scale, w: occlusion strength
    vec4 alpha;      // x: cutoff, y: mode (0 opaque, 1 mask, 2 blend)
    ivec4 textures;  // x: bit i set = slot i has a texture; y, z, w: channel read for
                     // metallic, roughness, occlusion (0..3)
    ivec4 normalEncoding;  // x: 1 = texel * 2 - 1 (glTF), 0 = scale/bias already give -1..1;
                           // y: 1 = blending scales only the diffuse part (UsdPreviewSurface)
    vec4 uvTransform[2 * RENDER_TEXTURE_COUNT];  // rows of a 2x3 affine map per slot
    vec4 texScale[RENDER_TEXTURE_COUNT];         // UsdUVTexture scale / bias per slot
    vec4 texBias[RENDER_TEXTURE_COUNT];
    vec4 dielectricF0;  // rgb: F0 of the non-metal part (the ior's, or a specular workflow's colour)
};

#define TONEMAP_NEUTRAL 0
#define TONEMAP_ACES 1
#define TONEMAP_NONE 2

struct DisplayPush {
    ivec4 size;   // x, y: image size; z: TONEMAP_*
    vec4 params;  // x: exposure scale 2^EV
};

// The visibility buffer's shading pass (visibility_shade.comp): set 1 of its layout.
#define VIS_BINDING_IDS 0         // per-sample triangle id + 1 (0: background), R32_SFLOAT
#define VIS_BINDING_DRAWS 1       // DrawUniforms of every draw, drawStride apart
#define VIS_BINDING_INDICES 2
#define VIS_BINDING_POSITIONS 3
#define VIS_BINDING_ATTRIBUTES 4  // render::VertexAttributes, 13 floats a vertex
#define VIS_BINDING_OUTPUT 5      // the resolved linear target
#define VIS_MAX_SAMPLES 8
#define VIS_MAX_TRIANGLES 16777215  // ids are exact integers in a float below 2^24

struct VisShadePush {
    ivec4 pass;   // x: material shaded (-1: none), y: draws, z: samples per pixel,
                  // w: drawStride in vec4s
    ivec4 rect;   // x, y: first pixel, z, w: size of the region dispatched
    ivec4 flags;  // x: 1 = the first dispatch (writes the background share and every pixel)
};

// Pushed with each draw call of the main pass: x = the call's first triangle within its draw
// (draws are split into runs of clusters that face the eye, backface_clusters.h).
struct RunPush {
    ivec4 run;
};

struct ShadowPush {
    mat4 lightModelViewProj;
};

#ifdef __cplusplus
}  // namespace heliograph::render::gpu_layout
#endif

#endif
