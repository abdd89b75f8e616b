// Set 3 of the PBR pipeline layout (render_interface.h): material textures, shadow map, IBL
// textures and the material's uniforms, as every shader that shades a surface declares them.
#ifndef HELIOGRAPH_MATERIAL_BINDINGS_GLSL
#define HELIOGRAPH_MATERIAL_BINDINGS_GLSL

layout(set = 3, binding = TEX_BASE_COLOR) uniform sampler2D baseColorTex;
layout(set = 3, binding = TEX_METALLIC) uniform sampler2D metallicTex;
layout(set = 3, binding = TEX_ROUGHNESS) uniform sampler2D roughnessTex;
layout(set = 3, binding = TEX_NORMAL) uniform sampler2D normalTex;
layout(set = 3, binding = TEX_OCCLUSION) uniform sampler2D occlusionTex;
layout(set = 3, binding = TEX_EMISSIVE) uniform sampler2D emissiveTex;
layout(set = 3, binding = BINDING_SHADOW_MAP) uniform sampler2DShadow shadowMap;
layout(set = 3, binding = BINDING_ENV_CUBE) uniform samplerCube envCube;
layout(set = 3, binding = BINDING_IRRADIANCE) uniform samplerCube irradianceCube;
layout(set = 3, binding = BINDING_PREFILTERED) uniform samplerCube prefilteredCube;
layout(set = 3, binding = BINDING_BRDF_LUT) uniform sampler2D brdfLut;
layout(set = 3, binding = BINDING_MATERIAL) uniform Material { MaterialUniforms material; };

#endif
