#include "formats/usd/shading_network.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "formats/usd/attributes.h"

namespace heliograph::usd {

namespace {
ShadeSource follow(const Stage& stage, const Prim& prim, const std::string& attr, int depth) {
    auto targets = stage.connections(prim, attr);
    if (targets.empty() || depth > 32) return {};
    const SdfPath& t = targets.front();
    const Prim* p = stage.find(t.primPath());
    if (!p) return {};
    std::string name = t.propertyName();
    if (p->typeName != "Shader" && !stage.connections(*p, name).empty())
        if (ShadeSource s = follow(stage, *p, name, depth + 1); s.prim) return s;
    return {p, name};
}

std::string mimeFor(const std::string& path) {
    std::string ext =
        std::filesystem::path(path.back() == ']' ? path.substr(0, path.size() - 1) : path).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".png") return "image/png";
    if (ext == ".jpg" || ext == ".jpeg") return "image/jpeg";
    if (ext == ".exr") return "image/x-exr";
    if (ext == ".hdr") return "image/vnd.radiance";
    if (ext == ".ktx2") return "image/ktx2";
    return {};
}

float srgbToLinear(float v) { return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f); }
}  // namespace

ShadeSource connectedSource(const Stage& stage, const Prim& prim, const std::string& attr) {
    return follow(stage, prim, attr, 0);
}

std::string shaderId(const Stage& stage, const Prim& p) { return readToken(stage, p, "info:id").value_or(""); }

const Value* inputValue(const Stage& stage, const Prim& shader, const std::string& input, const Layer** layer,
                        const Prim** holder) {
    ShadeSource s = connectedSource(stage, shader, input);
    if (s.prim && s.prim->typeName != "Shader") {
        if (holder) *holder = s.prim;
        return stage.attribute(*s.prim, s.property, nullptr, layer);
    }
    if (holder) *holder = &shader;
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
template std::optional<glm::vec2> inputVec<2>(const Stage&, const Prim&, const std::string&);
template std::optional<glm::vec3> inputVec<3>(const Stage&, const Prim&, const std::string&);
template std::optional<glm::vec4> inputVec<4>(const Stage&, const Prim&, const std::string&);

bool resolveTextureFile(const Stage& stage, const Prim& tex, const std::string& input, scene::TextureRef& ref,
                        std::vector<std::string>& warnings) {
    const Layer* layer = nullptr;
    const Value* file = inputValue(stage, tex, input, &layer);
    std::string resolved = file && layer ? stage.resolveAsset(*file, *layer) : std::string();
    if (resolved.empty()) {
        warnings.push_back(fmt::format("<{}>: texture has no file; using the fallback", tex.path.str()));
        return false;
    }
    std::string pkg, member;
    if (splitPackagePath(resolved, pkg, member)) {
        auto bytes = stage.resolver().read(resolved);
        if (!bytes) {
            warnings.push_back(fmt::format("<{}>: texture {} is not in the package", tex.path.str(), resolved));
            return false;
        }
        ref.bytes.assign(bytes->begin(), bytes->end());
    } else if (!stage.resolver().exists(resolved)) {
        warnings.push_back(fmt::format("<{}>: texture {} not found; using the fallback", tex.path.str(), resolved));
        return false;
    }
    ref.path = resolved;
    ref.mimeType = mimeFor(resolved);
    return true;
}

std::string declaredColorSpace(const Stage& stage, const Prim& shader, const std::string& input) {
    ShadeSource s = connectedSource(stage, shader, input);
    const Prim* holder = &shader;
    std::string name = input;
    if (s.prim && s.prim->typeName != "Shader") holder = s.prim, name = s.property;
    const Layer* layer = nullptr;
    stage.attribute(*holder, name, nullptr, &layer);
    std::string cs;
    if (const Value* v = stage.propertyField(*holder, name, "colorSpace")) v->asString(cs);
    if (cs.empty() && layer)
        if (const Value* d = layer->meta("customLayerData"); d && d->dictionary())
            if (const Value* c = d->dictionary()->find("colorSpace")) c->asString(cs);
    return cs;
}

bool toLinearRec709(glm::vec3& c, const std::string& cs) {
    if (cs.empty() || cs == "lin_rec709" || cs == "raw" || cs == "lin_rec709_scene" || cs == "auto") return true;
    if (cs == "srgb_texture" || cs == "sRGB" || cs == "srgb_rec709_scene") {
        c = glm::vec3(srgbToLinear(c.r), srgbToLinear(c.g), srgbToLinear(c.b));
        return true;
    }
    if (cs == "g22_rec709" || cs == "g18_rec709") {
        const float g = cs == "g22_rec709" ? 2.2f : 1.8f;
        c = glm::vec3(std::pow(std::max(c.r, 0.0f), g), std::pow(std::max(c.g, 0.0f), g),
                      std::pow(std::max(c.b, 0.0f), g));
        return true;
    }
    if (cs == "acescg" || cs == "lin_ap1" || cs == "lin_ap1_scene") {
        // AP1 (D60) to Rec.709 (D65) with the Bradford adaptation, rows.
        const glm::vec3 r(1.70505f, -0.62179f, -0.08326f), g(-0.13026f, 1.14080f, -0.01055f),
            b(-0.02400f, -0.12897f, 1.15297f);
        c = glm::vec3(glm::dot(r, c), glm::dot(g, c), glm::dot(b, c));
        return true;
    }
    return false;
}

}  // namespace heliograph::usd
