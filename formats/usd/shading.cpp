#include "formats/usd/shading.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "formats/usd/attributes.h"
#include "formats/usd/shading_mtlx_graph.h"
#include "formats/usd/shading_mtlx_surfaces.h"
#include "formats/usd/shading_network.h"
#include "formats/usd/shading_slots.h"

namespace heliograph::usd {

namespace {
scene::Wrap parseWrap(const std::string& w) {
    if (w == "mirror") return scene::Wrap::Mirror;
    if (w == "clamp") return scene::Wrap::Clamp;
    if (w == "black") return scene::Wrap::Black;
    return scene::Wrap::Repeat;  // repeat, useMetadata
}

struct Converter {
    const Stage& stage;
    std::vector<std::string>& warnings;
    ConvertedMaterial out;
    MtlxNodeReader nodes{stage, warnings};

    // Reads the st input chain: UsdTransform2d and UsdPrimvarReader_float2.
    void readSt(const Prim& tex, scene::TextureRef& ref) {
        ShadeSource st = connectedSource(stage, tex, "inputs:st");
        if (!st.prim) return;
        const Prim* reader = st.prim;
        if (shaderId(stage, *st.prim) == "UsdTransform2d") {
            const Prim& xf = *st.prim;
            if (auto r = inputFloat(stage, xf, "inputs:rotation")) ref.transform.rotation = glm::radians(*r);
            if (auto s = inputVec<2>(stage, xf, "inputs:scale")) ref.transform.scale = *s;
            if (auto t = inputVec<2>(stage, xf, "inputs:translation")) ref.transform.offset = *t;
            ShadeSource in = connectedSource(stage, xf, "inputs:in");
            reader = in.prim;
        }
        if (!reader) return;
        std::string id = shaderId(stage, *reader);
        if (id.rfind("UsdPrimvarReader", 0) == 0) {
            const Value* v = inputValue(stage, *reader, "inputs:varname", nullptr);
            std::string name;
            if (v && v->asString(name) && out.stPrimvar.empty()) out.stPrimvar = name;
        }
    }

    // A UsdUVTexture's output; `color` chooses the "auto" colour space (sRGB for colours).
    InputSignal uvTexture(const ShadeSource& src, bool color) {
        const Prim& tex = *src.prim;
        scene::TextureRef ref;
        const std::string& o = src.property;
        InputSignal s;
        s.kind = InputSignal::Kind::Texture;
        s.channel = o == "outputs:r" ? 0 : o == "outputs:g" ? 1 : o == "outputs:b" ? 2 : o == "outputs:a" ? 3 : -1;
        s.width = s.channel >= 0 ? 1 : o == "outputs:rgba" ? 4 : 3;
        if (!resolveTextureFile(stage, tex, "inputs:file", ref, warnings)) {
            // No texture: UsdUVTexture's fallback (0, 0, 0, 1 unless authored), as Storm reads it.
            glm::vec4 fallback(0.0f, 0.0f, 0.0f, 1.0f);
            if (auto f = inputVec<4>(stage, tex, "inputs:fallback"))
                fallback = *f;
            else if (auto f3 = inputVec<3>(stage, tex, "inputs:fallback"))
                fallback = glm::vec4(*f3, 1.0f);
            return InputSignal::constant(s.channel >= 0 ? glm::vec4(fallback[s.channel]) : fallback, s.width);
        }
        if (auto w = inputValue(stage, tex, "inputs:wrapS", nullptr)) {
            std::string v;
            if (w->asString(v)) ref.wrapS = parseWrap(v);
        }
        if (auto w = inputValue(stage, tex, "inputs:wrapT", nullptr)) {
            std::string v;
            if (w->asString(v)) ref.wrapT = parseWrap(v);
        }
        if (auto v = inputVec<4>(stage, tex, "inputs:scale")) s.scale = *v;
        if (auto v = inputVec<4>(stage, tex, "inputs:bias")) s.bias = *v;
        std::string cs = "auto";
        if (auto v = inputValue(stage, tex, "inputs:sourceColorSpace", nullptr)) v->asString(cs);
        // Unauthored, the colorSpace metadata of inputs:file (OpenUSD's per-attribute colour space)
        // says; USD's auto is sRGB for 8-bit colour inputs and linear for float images (.exr, .hdr).
        if (cs == "auto")
            if (std::string d = declaredColorSpace(stage, tex, "inputs:file"); !d.empty()) cs = d;
        const bool floatImage = ref.mimeType == "image/x-exr" || ref.mimeType == "image/vnd.radiance";
        ref.colorSpace = cs;
        ref.srgb = cs == "sRGB" || (cs == "auto" && color && s.channel < 0 && !floatImage);
        readSt(tex, ref);
        s.texture = std::move(ref);
        return s;
    }

    // A UsdPrimvarReader: its primvar, with the fallback a mesh without it shows.
    InputSignal primvarReader(const Prim& reader, int width) {
        InputSignal s;
        s.kind = InputSignal::Kind::Primvar;
        s.width = width;
        if (const Value* v = inputValue(stage, reader, "inputs:varname", nullptr)) v->asString(s.primvar);
        if (const Value* f = inputValue(stage, reader, "inputs:fallback", nullptr)) {
            double d;
            if (const NumArray* a = f->numbers())
                for (std::size_t i = 0; i < std::min<std::size_t>(4, a->data.size()); ++i)
                    s.value[int(i)] = float(a->data[i]);
            else if (f->asDouble(d))
                s.value = glm::vec4(float(d));
        }
        return s;
    }

    // What a UsdPreviewSurface input reads: a UsdUVTexture or UsdPrimvarReader (native
    // networks), MaterialX nodes (ND_UsdPreviewSurface_surfaceshader's), or a value.
    InputSignal signal(const Prim& surface, const std::string& input, int width, bool color) {
        ShadeSource src = connectedSource(stage, surface, input);
        if (src.prim && src.prim->typeName == "Shader") {
            const std::string id = shaderId(stage, *src.prim);
            if (id == "UsdUVTexture") return uvTexture(src, color);
            if (id.rfind("UsdPrimvarReader", 0) == 0) return primvarReader(*src.prim, width);
            if (id.rfind("ND_", 0) == 0) return nodes.node(*src.prim, src.property, 0);
            if (id != "UsdTransform2d")
                warnings.push_back(
                    fmt::format("<{}>: {} is connected to shader \"{}\", which is not supported; "
                                "its default is used",
                                surface.path.str(), input, id));
            return {};
        }
        return nodes.input(surface, input, width);
    }

    void previewSurface(const Prim& s) {
        scene::Material& m = out.material;
        SlotContext slots{s, out, warnings};
        glm::vec3 diffuse(0.18f), emissive(0.0f);
        const bool useSpecular =
            constantOnly(slots, "useSpecularWorkflow", signal(s, "inputs:useSpecularWorkflow", 1, false), 0.0f) != 0.0f;
        const glm::vec3 specular =
            constantColor(slots, "specularColor", signal(s, "inputs:specularColor", 3, true), glm::vec3(0.0f));
        float metallic = 0.0f, roughness = 0.5f;
        // Opacity from a primvar reader (per face or vertex, as Storm reads it): the mesh's
        // vertex colour alpha carries it, the factor stays 1.
        const InputSignal opacitySignal = signal(s, "inputs:opacity", 1, false);
        const bool opacityPrimvar = opacitySignal.kind == InputSignal::Kind::Primvar;
        if (opacityPrimvar) {
            out.opacityPrimvar = opacitySignal.primvar.empty() ? "displayOpacity" : opacitySignal.primvar;
            out.opacityPrimvarFallback = opacitySignal.value.x;
            m.vertexColor = true;
            if (opacitySignal.scale.x != 1.0f || opacitySignal.bias.x != 0.0f)
                slots.warnings.push_back(fmt::format("<{}>: opacity scales or offsets a primvar, which the renderer "
                                                     "cannot; the primvar is used as it is",
                                                     s.path.str()));
        }
        const float opacity = opacityPrimvar ? 1.0f : constantOnly(slots, "opacity", opacitySignal, 1.0f);
        const float threshold =
            constantOnly(slots, "opacityThreshold", signal(s, "inputs:opacityThreshold", 1, false), 0.0f);
        m.ior = constantOnly(slots, "ior", signal(s, "inputs:ior", 1, false), 1.5f);

        InputSignal base = signal(s, "inputs:diffuseColor", 3, true);
        if (base.isConstant()) diffuse = glm::vec3(base.value);
        // The specular workflow keeps diffuseColor as it is and takes specularColor as F0 (F90 = 1),
        // as Storm's previewSurface does: a red diffuse under a blue specular stays red.
        m.specularWorkflow = useSpecular;
        if (useSpecular) m.specularColor = glm::clamp(specular, 0.0f, 1.0f);
        if (!base.isConstant()) baseColorSlot(slots, "diffuseColor", base, diffuse, m.baseColorTexture);
        m.baseColorFactor = glm::vec4(diffuse, opacity);
        if (!useSpecular)
            scalarSlot(slots, "metallic", signal(s, "inputs:metallic", 1, false), metallic, m.metallicTexture);
        scalarSlot(slots, "roughness", signal(s, "inputs:roughness", 1, false), roughness, m.roughnessTexture);
        m.metallicFactor = std::clamp(metallic, 0.0f, 1.0f);
        m.roughnessFactor = std::clamp(roughness, 0.0f, 1.0f);
        colorSlot(slots, "emissiveColor", signal(s, "inputs:emissiveColor", 3, true), emissive, m.emissiveTexture);
        m.emissiveFactor = emissive;
        normalSlot(slots, "normal", signal(s, "inputs:normal", 3, false), m);
        float occlusion = 1.0f;
        scalarSlot(slots, "occlusion", signal(s, "inputs:occlusion", 1, false), occlusion, m.occlusionTexture);
        foldCoat(m, constantOnly(slots, "clearcoat", signal(s, "inputs:clearcoat", 1, false), 0.0f), glm::vec3(1.0f),
                 constantOnly(slots, "clearcoatRoughness", signal(s, "inputs:clearcoatRoughness", 1, false), 0.01f),
                 m.ior);
        const bool opacityVaries = opacitySignal.kind == InputSignal::Kind::Texture || opacityPrimvar;
        if (threshold > 0.0f) {
            m.alphaMode = scene::AlphaMode::Mask;
            m.alphaCutoff = threshold;
        } else if (opacity < 1.0f || opacityVaries) {
            m.alphaMode = scene::AlphaMode::Blend;
            m.specularThroughOpacity = true;
        }
    }

    void convert(const Prim& materialPrim) {
        out.material.name = materialPrim.path.str();
        const Prim* surface = surfaceShader(stage, materialPrim);
        if (!surface) {
            warnings.push_back(
                fmt::format("<{}>: no supported surface shader on outputs:surface; using defaults", out.material.name));
            return;
        }
        const std::string id = shaderId(stage, *surface);
        if (isMtlxSurfaceModel(id))
            convertMtlxSurface(stage, *surface, id, nodes, out, warnings);
        else
            previewSurface(*surface);
    }
};
}  // namespace

namespace {
bool isSurfaceModel(const std::string& id) {
    return id == "UsdPreviewSurface" || id == "ND_UsdPreviewSurface_surfaceshader" || isMtlxSurfaceModel(id);
}
}  // namespace

const Prim* surfaceShader(const Stage& stage, const Prim& material) {
    // outputs:surface, then the render contexts' (outputs:mtlx:surface, ...): the universal one
    // first, as UsdShadeMaterial::ComputeSurfaceSource does when asked for no context.
    std::vector<std::string> outputs{"outputs:surface"};
    for (auto& p : material.propertyNames)
        if (p != "outputs:surface" && p.rfind("outputs:", 0) == 0 && p.size() > 8 &&
            p.compare(p.size() - 8, 8, ":surface") == 0)
            outputs.push_back(p);
    for (auto& o : outputs) {
        ShadeSource s = connectedSource(stage, material, o);
        if (s.prim && s.prim->typeName == "Shader" && isSurfaceModel(shaderId(stage, *s.prim))) return s.prim;
    }
    return nullptr;
}

ConvertedMaterial convertMaterial(const Stage& stage, const Prim& material, std::vector<std::string>& warnings) {
    Converter c{stage, warnings, {}};
    c.convert(material);
    return std::move(c.out);
}

}  // namespace heliograph::usd
