#include "formats/usd/shading_mtlx_surfaces.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "formats/usd/shading_slots.h"

namespace heliograph::usd {

namespace {
float f0Of(float ior) {
    const float r = (ior - 1.0f) / (ior + 1.0f);
    return r * r;
}

class Model {
public:
    Model(const Stage& stage, const Prim& surface, MtlxNodeReader& nodes, ConvertedMaterial& out,
          std::vector<std::string>& warnings)
        : surface_(surface), nodes_(nodes), out_(out), warnings_(warnings), slots_{surface, out, warnings} {
        (void)stage;
    }

    InputSignal in(const std::string& name, int width) { return nodes_.input(surface_, "inputs:" + name, width); }
    float constant(const std::string& name, float fallback) {
        return constantOnly(slots_, name, in(name, 1), fallback);
    }
    glm::vec3 color(const std::string& name, glm::vec3 fallback) {
        return constantColor(slots_, name, in(name, 3), fallback);
    }
    bool flag(const std::string& name) { return constant(name, 0.0f) != 0.0f; }

    // weight * colour into a colour slot (either may vary, not both).
    void weightedColor(const std::string& weightName, float weightDefault, const std::string& colorName,
                       glm::vec3 colorDefault, glm::vec3& factor, scene::TextureRef& tex, bool base = false) {
        auto slot = [&](const InputSignal& c) {
            return base ? baseColorSlot(slots_, colorName, c, factor, tex)
                        : colorSlot(slots_, colorName, c, factor, tex);
        };
        InputSignal w = in(weightName, 1), c = in(colorName, 3);
        if (w.kind == InputSignal::Kind::Unset) w = InputSignal::constant(glm::vec4(weightDefault), 1);
        if (c.kind == InputSignal::Kind::Unset) c = InputSignal::constant(glm::vec4(colorDefault, 1.0f), 3);
        if (w.isConstant()) {
            applyAffine(c, glm::vec4(glm::vec3(w.value.x), 1.0f), glm::vec4(0.0f));
            slot(c);
        } else if (c.isConstant() && w.kind == InputSignal::Kind::Texture && w.channel >= 0) {
            warnings_.push_back(fmt::format("<{}>: {} from a texture channel cannot tint {}; {} is used as 1",
                                            surface_.path.str(), weightName, colorName, weightName));
            slot(c);
        } else {
            warnings_.push_back(
                fmt::format("<{}>: {} and {} both vary, which the renderer cannot hold; {} is used as 1",
                            surface_.path.str(), weightName, colorName, weightName));
            slot(c);
        }
    }

    // Lobes the renderer lacks: a warning when authored with a non-zero weight.
    void unsupported(std::initializer_list<const char*> weights) {
        for (const char* w : weights) {
            InputSignal s = in(w, 1);
            if (s.kind == InputSignal::Kind::Unset || (s.isConstant() && s.value.x == 0.0f)) continue;
            warnings_.push_back(fmt::format("<{}>: {} is not supported by the renderer; that lobe is left out",
                                            surface_.path.str(), w));
        }
    }

    void opacity(scene::Material& m, float alpha) {
        m.baseColorFactor.a = std::clamp(alpha, 0.0f, 1.0f);
        if (alpha < 1.0f) m.alphaMode = scene::AlphaMode::Blend;
    }

    void standardSurface() {
        scene::Material& m = out_.material;
        glm::vec3 base(0.8f);
        weightedColor("base", 0.8f, "base_color", glm::vec3(1.0f), base, m.baseColorTexture, true);
        m.baseColorFactor = glm::vec4(base, 1.0f);
        m.metallicFactor = 0.0f;
        scalarSlot(slots_, "metalness", in("metalness", 1), m.metallicFactor, m.metallicTexture);
        m.roughnessFactor = 0.2f;
        scalarSlot(slots_, "specular_roughness", in("specular_roughness", 1), m.roughnessFactor, m.roughnessTexture);
        m.ior = effectiveIor(constant("specular", 1.0f), color("specular_color", glm::vec3(1.0f)),
                             constant("specular_IOR", 1.5f));
        foldCoat(m, constant("coat", 0.0f), color("coat_color", glm::vec3(1.0f)), constant("coat_roughness", 0.1f),
                 constant("coat_IOR", 1.5f));
        emission("emission", 1.0f, "emission_color");
        glm::vec3 o = color("opacity", glm::vec3(1.0f));
        opacity(m, (o.r + o.g + o.b) / 3.0f);
        m.doubleSided = flag("thin_walled");
        normalSlot(slots_, "normal", in("normal", 3), m);
        unsupported(
            {"transmission", "subsurface", "sheen", "thin_film_thickness", "specular_anisotropy", "diffuse_roughness"});
    }

    void openPbrSurface() {
        scene::Material& m = out_.material;
        glm::vec3 base(0.8f);
        weightedColor("base_weight", 1.0f, "base_color", glm::vec3(0.8f), base, m.baseColorTexture, true);
        m.baseColorFactor = glm::vec4(base, 1.0f);
        m.metallicFactor = 0.0f;
        scalarSlot(slots_, "base_metalness", in("base_metalness", 1), m.metallicFactor, m.metallicTexture);
        m.roughnessFactor = 0.3f;
        scalarSlot(slots_, "specular_roughness", in("specular_roughness", 1), m.roughnessFactor, m.roughnessTexture);
        m.ior = effectiveIor(constant("specular_weight", 1.0f), color("specular_color", glm::vec3(1.0f)),
                             constant("specular_ior", 1.5f));
        foldCoat(m, constant("coat_weight", 0.0f), color("coat_color", glm::vec3(1.0f)),
                 constant("coat_roughness", 0.0f), constant("coat_ior", 1.6f));
        emission("emission_luminance", 0.0f, "emission_color");
        opacity(m, constant("geometry_opacity", 1.0f));
        m.doubleSided = flag("geometry_thin_walled");
        normalSlot(slots_, "geometry_normal", in("geometry_normal", 3), m);
        unsupported({"transmission_weight", "subsurface_weight", "fuzz_weight", "thin_film_weight",
                     "specular_roughness_anisotropy", "base_diffuse_roughness"});
    }

    void gltfPbr() {
        scene::Material& m = out_.material;
        glm::vec3 base(1.0f);
        baseColorSlot(slots_, "base_color", in("base_color", 3), base, m.baseColorTexture);
        m.metallicFactor = 1.0f;
        scalarSlot(slots_, "metallic", in("metallic", 1), m.metallicFactor, m.metallicTexture);
        m.roughnessFactor = 1.0f;
        scalarSlot(slots_, "roughness", in("roughness", 1), m.roughnessFactor, m.roughnessTexture);
        float occlusion = 1.0f;
        scalarSlot(slots_, "occlusion", in("occlusion", 1), occlusion, m.occlusionTexture);
        m.ior =
            effectiveIor(constant("specular", 1.0f), color("specular_color", glm::vec3(1.0f)), constant("ior", 1.5f));
        foldCoat(m, constant("clearcoat", 0.0f), glm::vec3(1.0f), constant("clearcoat_roughness", 0.0f), 1.5f);
        glm::vec3 emissive(0.0f);
        colorSlot(slots_, "emissive", in("emissive", 3), emissive, m.emissiveTexture);
        m.emissiveFactor = emissive;
        m.emissiveStrength = constant("emissive_strength", 1.0f);
        normalSlot(slots_, "normal", in("normal", 3), m);
        const float alpha = constant("alpha", 1.0f);
        m.baseColorFactor = glm::vec4(base, std::clamp(alpha, 0.0f, 1.0f));
        const int mode = int(constant("alpha_mode", 0.0f));
        m.alphaMode = mode == 1   ? scene::AlphaMode::Mask
                      : mode == 2 ? scene::AlphaMode::Blend
                                  : scene::AlphaMode::Opaque;
        m.alphaCutoff = constant("alpha_cutoff", 0.5f);
        unsupported({"transmission", "sheen_roughness", "iridescence", "thickness"});
        if (color("sheen_color", glm::vec3(0.0f)) != glm::vec3(0.0f))
            warnings_.push_back(fmt::format("<{}>: sheen_color is not supported by the renderer; that lobe is left out",
                                            surface_.path.str()));
    }

private:
    void emission(const std::string& weightName, float weightDefault, const std::string& colorName) {
        scene::Material& m = out_.material;
        glm::vec3 e(0.0f);
        weightedColor(weightName, weightDefault, colorName, glm::vec3(1.0f), e, m.emissiveTexture);
        m.emissiveFactor = e;
    }

    const Prim& surface_;
    MtlxNodeReader& nodes_;
    ConvertedMaterial& out_;
    std::vector<std::string>& warnings_;
    SlotContext slots_;
};
}  // namespace

bool isMtlxSurfaceModel(const std::string& id) {
    return id == "ND_standard_surface_surfaceshader" || id == "ND_open_pbr_surface_surfaceshader" ||
           id == "ND_gltf_pbr_surfaceshader" || id.rfind("ND_standard_surface_surfaceshader_", 0) == 0;
}

float effectiveIor(float weight, glm::vec3 tint, float ior) {
    const float lum = glm::dot(glm::clamp(tint, 0.0f, 1.0f), glm::vec3(0.2126f, 0.7152f, 0.0722f));
    const float f0 = std::clamp(weight * lum * f0Of(std::max(ior, 1.0f)), 0.0f, 0.99f);
    const float s = std::sqrt(f0);
    return (1.0f + s) / (1.0f - s);
}

void convertMtlxSurface(const Stage& stage, const Prim& surface, const std::string& id, MtlxNodeReader& nodes,
                        ConvertedMaterial& out, std::vector<std::string>& warnings) {
    Model model(stage, surface, nodes, out, warnings);
    if (id.rfind("ND_standard_surface", 0) == 0)
        model.standardSurface();
    else if (id == "ND_open_pbr_surface_surfaceshader")
        model.openPbrSurface();
    else
        model.gltfPbr();
}

}  // namespace heliograph::usd
