#include "formats/usd/shading.h"

#include "formats/usd/attributes.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace heliograph::usd {

namespace {
struct Source {
    const Prim* prim = nullptr;
    std::string property;  // "outputs:rgb" on a shader, or an interface input holding a value
};

// Follows a connection through NodeGraph/Material interface attributes to the shader output (or
// the interface attribute that holds the value).
Source connectedSource(const Stage& stage, const Prim& prim, const std::string& attr, int depth = 0) {
    auto targets = stage.connections(prim, attr);
    if (targets.empty() || depth > 32) return {};
    const SdfPath& t = targets.front();
    const Prim* p = stage.find(t.primPath());
    if (!p) return {};
    std::string name = t.propertyName();
    if (p->typeName != "Shader" && !stage.connections(*p, name).empty())
        if (Source s = connectedSource(stage, *p, name, depth + 1); s.prim) return s;
    return {p, name};
}

std::string shaderId(const Stage& stage, const Prim& p) {
    return readToken(stage, p, "info:id").value_or("");
}

// An input's value: its own, or the interface attribute it is connected to.
const Value* inputValue(const Stage& stage, const Prim& shader, const std::string& input, const Layer** layer) {
    Source s = connectedSource(stage, shader, input);
    if (s.prim && s.prim->typeName != "Shader") return stage.attribute(*s.prim, s.property, nullptr, layer);
    return stage.attribute(shader, input, nullptr, layer);
}

std::optional<float> inputFloat(const Stage& stage, const Prim& shader, const std::string& input) {
    const Value* v = inputValue(stage, shader, input, nullptr);
    double d;
    if (v && v->asDouble(d)) return static_cast<float>(d);
    return std::nullopt;
}

template <int N>
std::optional<glm::vec<N, float>> inputVec(const Stage& stage, const Prim& shader, const std::string& input) {
    const Value* v = inputValue(stage, shader, input, nullptr);
    const NumArray* a = v ? v->numbers() : nullptr;
    if (!a || static_cast<int>(a->data.size()) != N) return std::nullopt;
    glm::vec<N, float> out;
    for (int i = 0; i < N; ++i) out[i] = static_cast<float>(a->data[i]);
    return out;
}

scene::Wrap parseWrap(const std::string& w) {
    if (w == "mirror") return scene::Wrap::Mirror;
    if (w == "clamp") return scene::Wrap::Clamp;
    if (w == "black") return scene::Wrap::Black;
    return scene::Wrap::Repeat;  // repeat, useMetadata
}

std::string mimeFor(const std::string& path) {
    std::string ext = std::filesystem::path(path.back() == ']' ? path.substr(0, path.size() - 1) : path).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".png") return "image/png";
    if (ext == ".jpg" || ext == ".jpeg") return "image/jpeg";
    if (ext == ".exr") return "image/x-exr";
    if (ext == ".hdr") return "image/vnd.radiance";
    if (ext == ".ktx2") return "image/ktx2";
    return {};
}

struct Converter {
    const Stage& stage;
    std::vector<std::string>& warnings;
    ConvertedMaterial out;

    // Reads the st input chain: UsdTransform2d and UsdPrimvarReader_float2.
    void readSt(const Prim& tex, scene::TextureRef& ref) {
        Source st = connectedSource(stage, tex, "inputs:st");
        if (!st.prim) return;
        const Prim* reader = st.prim;
        if (shaderId(stage, *st.prim) == "UsdTransform2d") {
            const Prim& xf = *st.prim;
            if (auto r = inputFloat(stage, xf, "inputs:rotation")) ref.transform.rotation = glm::radians(*r);
            if (auto s = inputVec<2>(stage, xf, "inputs:scale")) ref.transform.scale = *s;
            if (auto t = inputVec<2>(stage, xf, "inputs:translation")) ref.transform.offset = *t;
            Source in = connectedSource(stage, xf, "inputs:in");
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

    // A UsdUVTexture feeding `input`; `color` chooses the "auto" colour space (sRGB for colours).
    scene::TextureRef readTexture(const Source& src, bool color) {
        scene::TextureRef ref;
        const Prim& tex = *src.prim;
        const Layer* layer = nullptr;
        const Value* file = inputValue(stage, tex, "inputs:file", &layer);
        std::string resolved = file && layer ? stage.resolveAsset(*file, *layer) : std::string();
        if (resolved.empty()) {
            warnings.push_back(fmt::format("<{}>: texture has no file; using the fallback", tex.path.str()));
            return ref;
        }
        std::string pkg, member;
        if (splitPackagePath(resolved, pkg, member)) {
            auto bytes = stage.resolver().read(resolved);
            if (!bytes) {
                warnings.push_back(fmt::format("<{}>: texture {} is not in the package", tex.path.str(), resolved));
                return ref;
            }
            ref.bytes.assign(bytes->begin(), bytes->end());
        } else if (!stage.resolver().exists(resolved)) {
            warnings.push_back(fmt::format("<{}>: texture {} not found; using the factor", tex.path.str(), resolved));
            return ref;
        }
        ref.path = resolved;
        ref.mimeType = mimeFor(resolved);
        const std::string& o = src.property;
        ref.channel = o == "outputs:r" ? 0 : o == "outputs:g" ? 1 : o == "outputs:b" ? 2 : o == "outputs:a" ? 3 : -1;
        if (auto w = inputValue(stage, tex, "inputs:wrapS", nullptr)) { std::string s; if (w->asString(s)) ref.wrapS = parseWrap(s); }
        if (auto w = inputValue(stage, tex, "inputs:wrapT", nullptr)) { std::string s; if (w->asString(s)) ref.wrapT = parseWrap(s); }
        if (auto s = inputVec<4>(stage, tex, "inputs:scale")) ref.scale = *s;
        if (auto b = inputVec<4>(stage, tex, "inputs:bias")) ref.bias = *b;
        std::string cs = "auto";
        if (auto v = inputValue(stage, tex, "inputs:sourceColorSpace", nullptr)) v->asString(cs);
        ref.srgb = cs == "sRGB" || (cs == "auto" && color && ref.channel < 0);
        readSt(tex, ref);
        return ref;
    }

    // The texture or primvar reader behind a surface input, if any.
    Source source(const Prim& surface, const std::string& input) {
        Source s = connectedSource(stage, surface, input);
        if (s.prim && s.prim->typeName == "Shader") return s;
        return {};
    }

    void convert(const Prim& materialPrim) {
        scene::Material& m = out.material;
        m.name = materialPrim.path.str();
        const Prim* surface = surfaceShader(stage, materialPrim);
        if (!surface) {
            warnings.push_back(fmt::format("<{}>: no UsdPreviewSurface on outputs:surface; using defaults", m.name));
            return;
        }
        const Prim& s = *surface;
        glm::vec3 diffuse = inputVec<3>(stage, s, "inputs:diffuseColor").value_or(glm::vec3(0.18f));
        glm::vec3 emissive = inputVec<3>(stage, s, "inputs:emissiveColor").value_or(glm::vec3(0.0f));
        glm::vec3 specular = inputVec<3>(stage, s, "inputs:specularColor").value_or(glm::vec3(0.0f));
        int useSpecular = static_cast<int>(inputFloat(stage, s, "inputs:useSpecularWorkflow").value_or(0.0f));
        float metallic = inputFloat(stage, s, "inputs:metallic").value_or(0.0f);
        float roughness = inputFloat(stage, s, "inputs:roughness").value_or(0.5f);
        float opacity = inputFloat(stage, s, "inputs:opacity").value_or(1.0f);
        float threshold = inputFloat(stage, s, "inputs:opacityThreshold").value_or(0.0f);
        m.ior = inputFloat(stage, s, "inputs:ior").value_or(1.5f);

        auto textureFor = [&](const std::string& input, bool color, scene::TextureRef& slot) {
            Source src = source(s, input);
            if (!src.prim) return false;
            std::string id = shaderId(stage, *src.prim);
            if (id == "UsdUVTexture") {
                slot = readTexture(src, color);
                return slot.valid();
            }
            if (id.rfind("UsdPrimvarReader", 0) == 0 && input == "inputs:diffuseColor") out.diffuseFromPrimvar = true;
            return false;
        };
        if (useSpecular) {
            glm::vec3 base;
            specularToMetallic(diffuse, specular, base, metallic);
            diffuse = base;
        }
        bool baseTex = textureFor("inputs:diffuseColor", true, m.baseColorTexture);
        m.baseColorFactor = glm::vec4(baseTex || out.diffuseFromPrimvar ? glm::vec3(1.0f) : diffuse, opacity);
        if (!useSpecular && textureFor("inputs:metallic", false, m.metallicTexture)) metallic = 1.0f;
        if (textureFor("inputs:roughness", false, m.roughnessTexture)) roughness = 1.0f;
        m.metallicFactor = std::clamp(metallic, 0.0f, 1.0f);
        m.roughnessFactor = std::clamp(roughness, 0.0f, 1.0f);
        m.emissiveFactor = textureFor("inputs:emissiveColor", true, m.emissiveTexture) ? glm::vec3(1.0f) : emissive;
        textureFor("inputs:normal", false, m.normalTexture);
        textureFor("inputs:occlusion", false, m.occlusionTexture);
        scene::TextureRef opacityTex;
        bool opacityConnected = textureFor("inputs:opacity", false, opacityTex);
        if (threshold > 0.0f) {
            m.alphaMode = scene::AlphaMode::Mask;
            m.alphaCutoff = threshold;
        } else if (opacity < 1.0f || opacityConnected) {
            m.alphaMode = scene::AlphaMode::Blend;
        }
    }
};
}  // namespace

void specularToMetallic(const glm::vec3& diffuse, const glm::vec3& specular, glm::vec3& baseColor, float& metallic) {
    const float dielectric = 0.04f;
    auto brightness = [](const glm::vec3& c) {
        return std::sqrt(0.299f * c.r * c.r + 0.587f * c.g * c.g + 0.114f * c.b * c.b);
    };
    float d = brightness(diffuse), sp = brightness(specular);
    float maxSpec = std::max({specular.r, specular.g, specular.b});
    if (sp < dielectric) {
        metallic = 0.0f;
    } else {
        // Solve a·m² + b·m + c = 0 for the metalness that reproduces both brightnesses.
        float a = dielectric;
        float b = d * (1.0f - maxSpec) / (1.0f - dielectric) + sp - 2.0f * dielectric;
        float c = dielectric - sp;
        float disc = std::max(b * b - 4.0f * a * c, 0.0f);
        metallic = std::clamp((-b + std::sqrt(disc)) / (2.0f * a), 0.0f, 1.0f);
    }
    glm::vec3 fromDiffuse = diffuse * ((1.0f - maxSpec) / (1.0f - dielectric) / std::max(1.0f - metallic, 1e-4f));
    glm::vec3 fromSpecular = (specular - glm::vec3(dielectric * (1.0f - metallic))) / std::max(metallic, 1e-4f);
    baseColor = glm::clamp(glm::mix(fromDiffuse, fromSpecular, metallic * metallic), 0.0f, 1.0f);
}

const Prim* surfaceShader(const Stage& stage, const Prim& material) {
    std::vector<std::string> outputs{"outputs:surface"};
    for (auto& p : material.propertyNames)
        if (p != "outputs:surface" && p.rfind("outputs:", 0) == 0 && p.size() > 8 &&
            p.compare(p.size() - 8, 8, ":surface") == 0)
            outputs.push_back(p);
    const Prim* any = nullptr;
    for (auto& o : outputs) {
        Source s = connectedSource(stage, material, o);
        if (!s.prim || s.prim->typeName != "Shader") continue;
        if (shaderId(stage, *s.prim) == "UsdPreviewSurface") return s.prim;
        if (!any) any = s.prim;
    }
    return any && shaderId(stage, *any) == "UsdPreviewSurface" ? any : nullptr;
}

ConvertedMaterial convertMaterial(const Stage& stage, const Prim& material, std::vector<std::string>& warnings) {
    Converter c{stage, warnings, {}};
    c.convert(material);
    return std::move(c.out);
}

}  // namespace heliograph::usd
