#include "formats/usd/attributes.h"

namespace heliograph::usd {

std::optional<double> readScalar(const Stage& stage, const Prim& prim, const std::string& name) {
    const Value* v = stage.attribute(prim, name);
    double d;
    if (v && v->asDouble(d)) return d;
    return std::nullopt;
}

std::optional<std::string> readToken(const Stage& stage, const Prim& prim, const std::string& name) {
    const Value* v = stage.attribute(prim, name);
    std::string s;
    if (v && v->asString(s)) return s;
    return std::nullopt;
}

std::optional<std::vector<double>> readTuple(const Stage& stage, const Prim& prim, const std::string& name, int n) {
    const Value* v = stage.attribute(prim, name);
    if (!v) return std::nullopt;
    if (const NumArray* a = v->numbers(); a && static_cast<int>(a->data.size()) == n) return a->data;
    double d;
    if (n == 1 && v->asDouble(d)) return std::vector<double>{d};
    return std::nullopt;
}

std::optional<glm::vec3> readVec3(const Stage& stage, const Prim& prim, const std::string& name) {
    auto t = readTuple(stage, prim, name, 3);
    if (!t) return std::nullopt;
    return glm::vec3((*t)[0], (*t)[1], (*t)[2]);
}

const NumArray* readArray(const Stage& stage, const Prim& prim, const std::string& name, int width) {
    const Value* v = stage.attribute(prim, name);
    if (!v) return nullptr;
    static const NumArray empty;
    if (auto* l = v->get<List>(); l && l->items.empty()) return &empty;
    const NumArray* a = v->numbers();
    if (!a || a->tuple) return nullptr;
    if (a->data.empty()) return a;
    return a->width == width ? a : nullptr;
}

std::vector<int> toInts(const NumArray& a) {
    std::vector<int> out(a.data.size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<int>(a.data[i]);
    return out;
}
std::vector<float> toFloats(const NumArray& a) {
    return std::vector<float>(a.data.begin(), a.data.end());
}
std::vector<glm::vec2> toVec2s(const NumArray& a) {
    std::vector<glm::vec2> out(a.data.size() / 2);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = {a.data[2 * i], a.data[2 * i + 1]};
    return out;
}
std::vector<glm::vec3> toVec3s(const NumArray& a) {
    std::vector<glm::vec3> out(a.data.size() / 3);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = {a.data[3 * i], a.data[3 * i + 1], a.data[3 * i + 2]};
    return out;
}

scene::Interpolation parseInterpolation(const std::string& t, scene::Interpolation fallback) {
    if (t == "constant") return scene::Interpolation::Constant;
    if (t == "uniform") return scene::Interpolation::Uniform;
    if (t == "vertex") return scene::Interpolation::Vertex;
    if (t == "varying") return scene::Interpolation::Varying;
    if (t == "faceVarying") return scene::Interpolation::FaceVarying;
    return fallback;
}

const char* interpolationName(scene::Interpolation i) {
    switch (i) {
    case scene::Interpolation::Constant: return "constant";
    case scene::Interpolation::Uniform: return "uniform";
    case scene::Interpolation::Vertex: return "vertex";
    case scene::Interpolation::Varying: return "varying";
    case scene::Interpolation::FaceVarying: return "faceVarying";
    }
    return "vertex";
}

namespace {
template <typename T> constexpr int widthOf();
template <> constexpr int widthOf<float>() { return 1; }
template <> constexpr int widthOf<glm::vec2>() { return 2; }
template <> constexpr int widthOf<glm::vec3>() { return 3; }
template <> constexpr int widthOf<glm::vec4>() { return 4; }
}  // namespace

template <typename T>
bool readPrimvar(const Stage& stage, const Prim& prim, const std::string& name, scene::Primvar<T>& out,
                 scene::Interpolation fallback) {
    constexpr int w = widthOf<T>();
    const NumArray* a = readArray(stage, prim, name, w);
    if (!a) {
        // A single value authored without brackets (constant primvars) is also accepted.
        const Value* v = stage.attribute(prim, name);
        const NumArray* t = v ? v->numbers() : nullptr;
        if (!t || !t->tuple || t->width != w) return false;
        a = t;
    }
    out.values.resize(a->data.size() / w);
    for (std::size_t i = 0; i < out.values.size(); ++i) {
        if constexpr (w == 1) out.values[i] = static_cast<float>(a->data[i]);
        else
            for (int k = 0; k < w; ++k) out.values[i][k] = static_cast<float>(a->data[i * w + k]);
    }
    out.indices.clear();
    if (const NumArray* idx = readArray(stage, prim, name + ":indices", 1)) out.indices = toInts(*idx);
    out.interpolation = fallback;
    if (const Value* interp = stage.propertyField(prim, name, "interpolation")) {
        std::string s;
        if (interp->asString(s)) out.interpolation = parseInterpolation(s, fallback);
    }
    return !out.values.empty();
}

template bool readPrimvar<float>(const Stage&, const Prim&, const std::string&, scene::Primvar<float>&, scene::Interpolation);
template bool readPrimvar<glm::vec2>(const Stage&, const Prim&, const std::string&, scene::Primvar<glm::vec2>&, scene::Interpolation);
template bool readPrimvar<glm::vec3>(const Stage&, const Prim&, const std::string&, scene::Primvar<glm::vec3>&, scene::Interpolation);
template bool readPrimvar<glm::vec4>(const Stage&, const Prim&, const std::string&, scene::Primvar<glm::vec4>&, scene::Interpolation);

}  // namespace heliograph::usd
