// Material texture reads shared by the PBR pass and the masked shadow pass: the slot's 2x3 UV
// transform (KHR_texture_transform / UsdTransform2d), then UsdUVTexture's scale and bias.
// The including shader declares `material` (MaterialUniforms) first.
#ifndef HELIOGRAPH_MATERIAL_GLSL
#define HELIOGRAPH_MATERIAL_GLSL

vec4 sampleMaterialAt(sampler2D tex, int slot, vec2 uv0) {
    vec4 r0 = material.uvTransform[2 * slot], r1 = material.uvTransform[2 * slot + 1];
    vec2 uv = vec2(dot(r0.xy, uv0) + r0.z, dot(r1.xy, uv0) + r1.z);
    return texture(tex, uv) * material.texScale[slot] + material.texBias[slot];
}

// The same read with an explicit footprint (compute shaders have no implicit derivatives): the
// affine transform maps uv differences by its linear part.
vec4 sampleMaterialGrad(sampler2D tex, int slot, vec2 uv0, vec2 dx0, vec2 dy0) {
    vec4 r0 = material.uvTransform[2 * slot], r1 = material.uvTransform[2 * slot + 1];
    vec2 uv = vec2(dot(r0.xy, uv0) + r0.z, dot(r1.xy, uv0) + r1.z);
    vec2 dx = vec2(dot(r0.xy, dx0), dot(r1.xy, dx0)), dy = vec2(dot(r0.xy, dy0), dot(r1.xy, dy0));
    return textureGrad(tex, uv, dx, dy) * material.texScale[slot] + material.texBias[slot];
}

#endif
