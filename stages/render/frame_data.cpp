#include "stages/render/frame_data.h"

#include <fmt/format.h>

#include <cmath>

namespace heliograph::render {

std::array<const scene::TextureRef*, RENDER_TEXTURE_COUNT> materialTextureRefs(const scene::Material& m) {
    return {&m.baseColorTexture, &m.metallicTexture,  &m.roughnessTexture,
            &m.normalTexture,    &m.occlusionTexture, &m.emissiveTexture};
}

gpu_layout::MaterialUniforms materialUniforms(const scene::Material& m, int present) {
    gpu_layout::MaterialUniforms u{};
    u.baseColorFactor = m.baseColorFactor;
    u.emissive = glm::vec4(m.emissiveFactor * m.emissiveStrength, 0.0f);
    u.params = glm::vec4(m.metallicFactor, m.roughnessFactor, m.normalScale, m.occlusionStrength);
    // Dielectric F0 from the index of refraction (glTF KHR_materials_ior: 1.5 -> 0.04); ior 1
    // gives F0 = 0, a purely Lambertian dielectric. UsdPreviewSurface's specular workflow gives
    // its specularColor instead (Storm's previewSurface: F0 = specularColor, F90 = 1).
    const float r = (m.ior - 1.0f) / (m.ior + 1.0f);
    u.dielectricF0 = glm::vec4(m.specularWorkflow ? m.specularColor : glm::vec3(r * r), 0.0f);
    const float mode = m.alphaMode == scene::AlphaMode::Mask    ? 1.0f
                       : m.alphaMode == scene::AlphaMode::Blend ? 2.0f
                                                                : 0.0f;
    u.alpha = glm::vec4(m.alphaCutoff, mode, 0.0f, 0.0f);
    auto channelOr = [](int c, int fallback) { return c >= 0 && c <= 3 ? c : fallback; };
    u.textures = glm::ivec4(present, channelOr(m.metallicTexture.channel, 0), channelOr(m.roughnessTexture.channel, 0),
                            channelOr(m.occlusionTexture.channel, 0));
    // glTF normal maps store n * 0.5 + 0.5 with scale 1 / bias 0; USD authors scale 2 / bias -1
    // so that the texture already reads -1..1.
    const bool defaultScaleBias = m.normalTexture.scale == glm::vec4(1.0f) && m.normalTexture.bias == glm::vec4(0.0f);
    u.normalEncoding = glm::ivec4(defaultScaleBias ? 1 : 0, m.specularThroughOpacity ? 1 : 0, 0, 0);
    auto refs = materialTextureRefs(m);
    for (int slot = 0; slot < RENDER_TEXTURE_COUNT; ++slot) {
        const scene::TextureTransform& t = refs[slot]->transform;
        // uv' = T R S uv in the scene's lower-left origin; then Vulkan's top-left: v_vk = 1 - v'.
        const float c = std::cos(t.rotation), s = std::sin(t.rotation);
        glm::vec3 row0(c * t.scale.x, -s * t.scale.y, t.offset.x);
        glm::vec3 row1(s * t.scale.x, c * t.scale.y, t.offset.y);
        row1 = glm::vec3(-row1.x, -row1.y, 1.0f - row1.z);
        u.uvTransform[2 * slot] = glm::vec4(row0, 0.0f);
        u.uvTransform[2 * slot + 1] = glm::vec4(row1, 0.0f);
        u.texScale[slot] = refs[slot]->scale;
        u.texBias[slot] = refs[slot]->bias;
    }
    return u;
}

bool isDirectLight(const scene::Light& l) { return l.type != scene::LightType::Dome; }

LightSetup buildLights(const std::vector<scene::Light>& lights, const RenderSettings& settings,
                       const glm::dvec3& keyDirection) {
    LightSetup out;
    auto& u = out.uniforms;
    int n = 0;
    int brightestDistant = -1;
    float brightest = -1.0f;
    bool anyDirect = false;
    for (const scene::Light& l : lights) {
        if (!isDirectLight(l)) continue;
        anyDirect = true;
        if (n == RENDER_MAX_LIGHTS) {
            out.warnings.push_back(
                fmt::format("more than {} lights: {} and later ones are ignored", RENDER_MAX_LIGHTS, l.name));
            break;
        }
        gpu_layout::LightData& d = u.lights[n];
        const glm::dmat4& m = l.worldTransform;
        const glm::vec3 position(m[3]);
        const glm::vec3 forward = glm::normalize(glm::vec3(-m[2]));  // the light looks down local -Z
        glm::vec3 value = l.radiance();
        switch (l.type) {
            case scene::LightType::Distant: {
                // Radiance over a disc of the given angular diameter, or (angle 0, glTF) lux.
                const double half = glm::radians(double(l.angle)) * 0.5;
                if (l.angle > 0.0f && !l.normalize) value *= float(M_PI * std::sin(half) * std::sin(half));
                d.position = glm::vec4(-forward, LIGHT_DISTANT);
                d.params.w = float(std::sin(std::min(half, M_PI / 2)));  // the disc (0: a delta light)
                float lum = glm::dot(value, glm::vec3(0.2126f, 0.7152f, 0.0722f));
                if (lum > brightest) brightest = lum, brightestDistant = n;
                break;
            }
            case scene::LightType::Sphere: {
                // The sphere is in the light's space: its world radius follows the transform's
                // (largest) scale, and so does the power it emits.
                const double scale = std::max(
                    {glm::length(glm::dvec3(m[0])), glm::length(glm::dvec3(m[1])), glm::length(glm::dvec3(m[2]))});
                const float radius = float(l.radius * scale);
                if (!l.normalize) value *= float(M_PI) * radius * radius;
                d.position = glm::vec4(position, LIGHT_POINT);
                d.params.w = radius;  // area light: see pbr.frag's areaLobe
                break;
            }
            case scene::LightType::Point:
                d.position = glm::vec4(position, LIGHT_POINT);
                break;
            case scene::LightType::Spot: {
                d.position = glm::vec4(position, LIGHT_SPOT);
                const float cosOuter = std::cos(l.outerConeAngle), cosInner = std::cos(l.innerConeAngle);
                const float scale = 1.0f / std::max(cosInner - cosOuter, 1e-4f);
                d.spot = glm::vec4(forward, 0.0f);
                d.params = glm::vec4(scale, -cosOuter * scale, 0.0f, 0.0f);
                break;
            }
            default:
                break;
        }
        d.color = glm::vec4(value, l.range);
        ++n;
    }
    if (!anyDirect && settings.keyLight && n < RENDER_MAX_LIGHTS) {
        gpu_layout::LightData& d = u.lights[n];
        d.position = glm::vec4(glm::vec3(glm::normalize(keyDirection)), LIGHT_DISTANT);
        d.color = glm::vec4(glm::vec3(settings.keyLightIntensity), 0.0f);
        brightestDistant = n;
        ++n;
    }
    if (brightestDistant >= 0 && settings.shadows) {
        u.lights[brightestDistant].params.z = 1.0f;
        out.shadowedDirection = glm::dvec3(glm::vec3(u.lights[brightestDistant].position));
    }
    u.count = glm::ivec4(n, 0, 0, 0);
    return out;
}

}  // namespace heliograph::render
