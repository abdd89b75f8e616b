#include "formats/usd/shading_slots.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace heliograph::usd {

namespace {
void warn(SlotContext& c, const std::string& input, const std::string& what) {
    c.warnings.push_back(fmt::format("<{}>: {} {}", c.surface.path.str(), input, what));
}

void takeTexture(SlotContext& c, const InputSignal& s, scene::TextureRef& tex, int channel) {
    tex = s.texture;
    tex.scale = s.scale;
    tex.bias = s.bias;
    tex.channel = channel;
    if (!s.primvar.empty() && c.out.stPrimvar.empty()) c.out.stPrimvar = s.primvar;
}

float f0Of(float ior) {
    const float r = (ior - 1.0f) / (ior + 1.0f);
    return r * r;
}

bool colorInto(SlotContext& c, const std::string& input, const InputSignal& s, glm::vec3& factor,
               scene::TextureRef& tex, bool primvarAllowed) {
    switch (s.kind) {
        case InputSignal::Kind::Unset:
            return true;
        case InputSignal::Kind::Constant:
            factor = glm::vec3(s.value);
            return true;
        case InputSignal::Kind::Texture:
            if (s.channel >= 0) {
                warn(c, input,
                     "reads one channel of a texture as a colour, which the renderer cannot; the factor "
                     "is used");
                return false;
            }
            takeTexture(c, s, tex, -1);
            factor = glm::vec3(1.0f);
            return true;
        case InputSignal::Kind::Primvar:
            if (primvarAllowed) {
                c.out.colorPrimvar = s.primvar.empty() ? "displayColor" : s.primvar;
                c.out.colorPrimvarFallback = glm::vec3(s.value);
                c.out.material.vertexColor = true;
                factor = glm::vec3(s.scale);
                if (s.bias != glm::vec4(0.0f))
                    warn(c, input, "adds an offset to a primvar, which the renderer cannot; the offset is left out");
                return true;
            }
            break;
        case InputSignal::Kind::Texcoord:
            break;
    }
    warn(c, input, "is driven by a value the renderer cannot use for it; the factor is used");
    return false;
}
}  // namespace

bool colorSlot(SlotContext& c, const std::string& input, const InputSignal& s, glm::vec3& factor,
               scene::TextureRef& tex) {
    return colorInto(c, input, s, factor, tex, false);
}

bool baseColorSlot(SlotContext& c, const std::string& input, const InputSignal& s, glm::vec3& factor,
                   scene::TextureRef& tex) {
    return colorInto(c, input, s, factor, tex, true);
}

bool scalarSlot(SlotContext& c, const std::string& input, const InputSignal& s, float& factor, scene::TextureRef& tex) {
    switch (s.kind) {
        case InputSignal::Kind::Unset:
            return true;
        case InputSignal::Kind::Constant:
            factor = s.value.x;
            return true;
        case InputSignal::Kind::Texture:
            takeTexture(c, s, tex, s.channel >= 0 ? s.channel : 0);
            factor = 1.0f;
            return true;
        default:
            break;
    }
    warn(c, input, "is driven by a value the renderer cannot use for it; the factor is used");
    return false;
}

float constantOnly(SlotContext& c, const std::string& input, const InputSignal& s, float fallback) {
    if (s.kind == InputSignal::Kind::Unset) return fallback;
    if (s.isConstant()) return s.value.x;
    warn(c, input, fmt::format("varies over the surface, which the renderer cannot hold; {} is used", fallback));
    return fallback;
}

glm::vec3 constantColor(SlotContext& c, const std::string& input, const InputSignal& s, glm::vec3 fallback) {
    if (s.kind == InputSignal::Kind::Unset) return fallback;
    if (s.isConstant()) return glm::vec3(s.value);
    warn(c, input, "varies over the surface, which the renderer cannot hold; its default is used");
    return fallback;
}

void normalSlot(SlotContext& c, const std::string& input, const InputSignal& s, scene::Material& m) {
    if (s.kind == InputSignal::Kind::Unset || s.isConstant()) return;
    if (s.kind != InputSignal::Kind::Texture || s.channel >= 0) {
        warn(c, input, "is not a normal map; the surface normal is used");
        return;
    }
    takeTexture(c, s, m.normalTexture, -1);
    if (s.normalMap) m.normalScale = s.normalScale;
}

void foldCoat(scene::Material& m, float weight, glm::vec3 color, float roughness, float ior) {
    weight = std::clamp(weight, 0.0f, 1.0f);
    if (weight <= 0.0f) return;
    glm::vec3 tint = glm::mix(glm::vec3(1.0f), glm::clamp(color, 0.0f, 1.0f), weight);
    m.baseColorFactor = glm::vec4(glm::vec3(m.baseColorFactor) * tint, m.baseColorFactor.a);
    roughness = std::clamp(roughness, 0.0f, 1.0f);
    if (roughness < m.roughnessFactor) m.roughnessFactor = glm::mix(m.roughnessFactor, roughness, weight);
    const float coatF0 = weight * f0Of(std::max(ior, 1.0f));
    if (m.metallicFactor < 1.0f && coatF0 > f0Of(m.ior)) {
        const float s = std::sqrt(std::min(coatF0, 0.99f));
        m.ior = (1.0f + s) / (1.0f - s);
    }
}

}  // namespace heliograph::usd
