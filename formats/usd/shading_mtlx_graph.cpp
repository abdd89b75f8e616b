#include "formats/usd/shading_mtlx_graph.h"

#include <fmt/format.h>

#include <algorithm>

#include "formats/usd/mtlx_types.h"
#include "formats/usd/shading_network.h"

namespace heliograph::usd {

namespace {
constexpr int kMaxDepth = 64;

std::string typeOf(const Stage& stage, const Prim& prim, const std::string& property) {
    auto op = stage.propertyOpinion(prim, property, "");
    return op ? op.spec->typeName : std::string();
}

glm::vec4 numbersOf(const Value& v, int& width) {
    glm::vec4 out(0.0f);
    double d;
    if (const NumArray* a = v.numbers(); a && a->data.size() <= 4 && !a->data.empty()) {
        width = int(a->data.size());
        for (int i = 0; i < width; ++i) out[i] = float(a->data[i]);
    } else if (v.asDouble(d)) {
        width = 1;
        out = glm::vec4(float(d));
    } else {
        width = 0;
    }
    return out;
}

// A value of `from` components as one of `to` (MaterialX's convert and the implicit
// broadcast of a float operand): a scalar fills every component, a colour3 gains alpha 1.
glm::vec4 widen(glm::vec4 v, int from, int to) {
    if (from == 1) return glm::vec4(v.x);
    if (from == 3 && to == 4) return glm::vec4(glm::vec3(v), 1.0f);
    return v;
}

scene::Wrap addressMode(const std::string& m) {
    if (m == "clamp") return scene::Wrap::Clamp;
    if (m == "mirror") return scene::Wrap::Mirror;
    if (m == "constant") return scene::Wrap::Black;
    return scene::Wrap::Repeat;  // periodic
}

int channelIndex(char c) {
    switch (c) {
        case 'r':
        case 'x':
            return 0;
        case 'g':
        case 'y':
            return 1;
        case 'b':
        case 'z':
            return 2;
        case 'a':
        case 'w':
            return 3;
        case '0':
            return 4;  // the constant 0 and 1 of swizzle strings
        case '1':
            return 5;
        default:
            return -1;
    }
}
}  // namespace

int valueTypeWidth(const std::string& t) {
    if (t == "float" || t == "double" || t == "half" || t == "int" || t == "bool") return 1;
    if (t.size() > 1 && (t.back() == '2' || t.back() == '3' || t.back() == '4') && t.find("[]") == std::string::npos)
        return t.back() - '0';
    if (t.size() > 2 && t.compare(t.size() - 2, 2, "2f") == 0) return 2;
    if (t.size() > 2 && (t.compare(t.size() - 2, 2, "3f") == 0 || t.compare(t.size() - 2, 2, "3d") == 0)) return 3;
    if (t.size() > 2 && (t.compare(t.size() - 2, 2, "4f") == 0 || t.compare(t.size() - 2, 2, "4d") == 0)) return 4;
    return 0;
}

void MtlxNodeReader::warn(const Prim& node, const std::string& message) {
    if (warned_.insert(node.path.str() + "|" + message).second)
        warnings_.push_back(fmt::format("<{}>: {}", node.path.str(), message));
}

InputSignal MtlxNodeReader::input(const Prim& shader, const std::string& name, int width, int depth) {
    ShadeSource s = connectedSource(stage_, shader, name);
    if (s.prim && s.prim->typeName == "Shader") {
        if (depth > kMaxDepth) {
            warn(shader, fmt::format("{} is connected through more than {} nodes (a cycle?); it keeps its default",
                                     name, kMaxDepth));
            return {};
        }
        return node(*s.prim, s.property, depth + 1);
    }
    const Prim* holder = nullptr;
    const Value* v = inputValue(stage_, shader, name, nullptr, &holder);
    if (!v) return {};
    int w = 0;
    glm::vec4 value = numbersOf(*v, w);
    if (w == 0) return {};
    std::string type;
    if (holder) stage_.attribute(*holder, s.prim ? s.property : name, &type);
    if ((type == "color3f" || type == "color4f") && holder) {
        glm::vec3 c(value);
        const std::string cs = declaredColorSpace(stage_, shader, name);
        if (!toLinearRec709(c, cs))
            warn(*holder,
                 fmt::format("{}: colour space \"{}\" is not known; the value is read as linear Rec.709", name, cs));
        value = glm::vec4(c, value.w);
    }
    return InputSignal::constant(widen(value, w, width), width);
}

InputSignal MtlxNodeReader::inputOr(const Prim& node, const std::string& name, int width, glm::vec4 fallback,
                                    int depth) {
    InputSignal s = input(node, "inputs:" + name, width, depth);
    return s.kind == InputSignal::Kind::Unset ? InputSignal::constant(fallback, width) : s;
}

std::string MtlxNodeReader::stringInput(const Prim& node, const std::string& name, const std::string& fallback) {
    std::string out;
    const Value* v = inputValue(stage_, node, "inputs:" + name, nullptr);
    return v && v->asString(out) ? out : fallback;
}

InputSignal MtlxNodeReader::node(const Prim& n, const std::string& output, int depth) {
    const std::string id = shaderId(stage_, n);
    const std::string cat = mtlx::categoryOf(id);
    int width = valueTypeWidth(typeOf(stage_, n, output));
    if (width == 0) width = valueTypeWidth(typeOf(stage_, n, "outputs:out"));
    if (width == 0) width = 1;
    if (cat == "constant") return inputOr(n, "value", width, glm::vec4(0.0f), depth);
    if (cat == "image" || cat == "tiledimage") return image(n, width, cat == "tiledimage", depth);
    if (cat == "texcoord") {
        InputSignal s;
        s.kind = InputSignal::Kind::Texcoord;
        s.width = 2;
        if (const Value* v = inputValue(stage_, n, "inputs:index", nullptr); v) {
            double i = 0;
            if (v->asDouble(i) && i != 0) warn(n, "texcoord index other than 0 is read as uv set 0");
        }
        return s;
    }
    if (cat == "geompropvalue") return primvar(n, stringInput(n, "geomprop", ""), width, depth);
    if (cat == "UsdPrimvarReader") return primvar(n, stringInput(n, "varname", ""), width, depth);
    if (cat == "normalmap") return normalMap(n, depth);
    if (cat == "multiply" || cat == "add" || cat == "subtract" || cat == "divide")
        return arithmetic(n, cat, width, depth);
    if (cat == "mix") return mix(n, width, depth);
    if (cat == "dot") return inputOr(n, "in", width, glm::vec4(0.0f), depth);
    if (cat == "extract") {
        InputSignal in = input(n, "inputs:in", valueTypeWidth(typeOf(stage_, n, "inputs:in")), depth);
        double index = 0;
        if (const Value* v = inputValue(stage_, n, "inputs:index", nullptr)) v->asDouble(index);
        return select(n, in, std::string(1, "rgba"[std::clamp(int(index), 0, 3)]), 1);
    }
    if (cat == "swizzle") {
        InputSignal in = input(n, "inputs:in", valueTypeWidth(typeOf(stage_, n, "inputs:in")), depth);
        return select(n, in, stringInput(n, "channels", ""), width);
    }
    if (cat == "separate2" || cat == "separate3" || cat == "separate4") {
        InputSignal in = input(n, "inputs:in", valueTypeWidth(typeOf(stage_, n, "inputs:in")), depth);
        const char c = output.empty() ? 'r' : output.back();  // outr / outx ... outa / outw
        return select(n, in, std::string(1, c), 1);
    }
    if (cat == "convert") {
        const int from = valueTypeWidth(typeOf(stage_, n, "inputs:in"));
        return convert(n, input(n, "inputs:in", from ? from : width, depth), width);
    }
    if (cat == "combine2" || cat == "combine3" || cat == "combine4") return combine(n, width, depth);
    warn(n, fmt::format("MaterialX node {} is not supported; the input it feeds keeps its default",
                        id.empty() ? std::string("without info:id") : id));
    return {};
}

InputSignal MtlxNodeReader::texcoordOf(const Prim& n, const std::string& name, int depth) {
    InputSignal uv = input(n, name, 2, depth);
    if (uv.kind == InputSignal::Kind::Texcoord) return uv;
    if (uv.kind != InputSignal::Kind::Unset)
        warn(n, fmt::format("{} is not a texture coordinate the renderer can hold; uv set 0 is used", name));
    InputSignal def;
    def.kind = InputSignal::Kind::Texcoord;
    def.width = 2;
    return def;
}

InputSignal MtlxNodeReader::image(const Prim& n, int width, bool tiled, int depth) {
    InputSignal s;
    s.kind = InputSignal::Kind::Texture;
    s.width = width;
    if (!resolveTextureFile(stage_, n, "inputs:file", s.texture, warnings_))
        return inputOr(n, "default", width, glm::vec4(0.0f), depth);
    const std::string cs = declaredColorSpace(stage_, n, "inputs:file");
    s.texture.colorSpace = cs;
    s.texture.srgb = cs == "srgb_texture" || cs == "sRGB";
    if (cs == "acescg" || cs == "lin_ap1")
        warn(n, fmt::format("texture colour space {} is read as linear without converting its primaries", cs));
    else if (!cs.empty() && cs != "lin_rec709" && cs != "raw" && !s.texture.srgb)
        warn(n, fmt::format("texture colour space \"{}\" is not known; read as linear Rec.709", cs));
    s.texture.wrapS = addressMode(stringInput(n, "uaddressmode", "periodic"));
    s.texture.wrapT = addressMode(stringInput(n, "vaddressmode", "periodic"));
    InputSignal uv = texcoordOf(n, "inputs:texcoord", depth);
    if (tiled) {
        // NG_tiledimage: uv * uvtiling - uvoffset / uvtiling.
        InputSignal tiling = inputOr(n, "uvtiling", 2, glm::vec4(1.0f), depth);
        InputSignal offset = inputOr(n, "uvoffset", 2, glm::vec4(0.0f), depth);
        if (!tiling.isConstant() || !offset.isConstant() || tiling.value.x == 0 || tiling.value.y == 0 ||
            !applyAffine(uv, tiling.value, -offset.value / glm::vec4(tiling.value.x, tiling.value.y, 1, 1)))
            warn(n, "uvtiling / uvoffset that are not constants are not supported; ignored");
    }
    s.texture.transform = uv.uv;
    s.primvar = uv.primvar;
    s.channel = width == 1 ? 0 : -1;
    return s;
}

InputSignal MtlxNodeReader::normalMap(const Prim& n, int depth) {
    InputSignal in = inputOr(n, "in", 3, glm::vec4(0.5f, 0.5f, 1.0f, 0.0f), depth);
    const std::string space = stringInput(n, "space", "tangent");
    if (space == "object")
        warn(n,
             "an object-space normal map is read as tangent space (the same where the uv frame follows the "
             "object's axes)");
    InputSignal scale = inputOr(n, "scale", 1, glm::vec4(1.0f), depth);
    if (!scale.isConstant()) warn(n, "a normal map scale that is not a constant is not supported; 1 is used");
    if (in.kind == InputSignal::Kind::Constant) return InputSignal::constant(glm::vec4(0, 0, 1, 0), 3);
    if (in.kind != InputSignal::Kind::Texture) {
        warn(n, "a normal map not read from an image is not supported; the surface normal is used");
        return {};
    }
    applyAffine(in, glm::vec4(2.0f), glm::vec4(-1.0f));
    in.normalMap = true;
    in.normalScale = scale.isConstant() ? scale.value.x : 1.0f;
    return in;
}

InputSignal MtlxNodeReader::arithmetic(const Prim& n, const std::string& cat, int width, int depth) {
    const bool product = cat == "multiply" || cat == "divide";
    const int w2 = std::max(1, valueTypeWidth(typeOf(stage_, n, "inputs:in2")));
    InputSignal a = inputOr(n, "in1", width, glm::vec4(0.0f), depth);
    InputSignal b = inputOr(n, "in2", w2, glm::vec4(product ? 1.0f : 0.0f), depth);
    const glm::vec4 bv = widen(b.value, b.width, width);
    if (a.isConstant() && b.isConstant()) {
        glm::vec4 v = cat == "multiply"   ? a.value * bv
                      : cat == "add"      ? a.value + bv
                      : cat == "subtract" ? a.value - bv
                                          : a.value / bv;
        return InputSignal::constant(v, width);
    }
    bool ok = false;
    if (b.isConstant()) {
        ok = cat == "multiply" ? applyAffine(a, bv, glm::vec4(0.0f))
             : cat == "add"    ? applyAffine(a, glm::vec4(1.0f), bv)
             : cat == "subtract"
                 ? applyAffine(a, glm::vec4(1.0f), -bv)
                 : glm::all(glm::notEqual(bv, glm::vec4(0.0f))) && applyAffine(a, 1.0f / bv, glm::vec4(0.0f));
        if (ok) return a;
    } else if (a.isConstant() && cat != "divide") {
        const glm::vec4 av = widen(a.value, a.width, width);
        b.width = width;
        ok = cat == "multiply" ? applyAffine(b, av, glm::vec4(0.0f))
             : cat == "add"    ? applyAffine(b, glm::vec4(1.0f), av)
                               : applyAffine(b, glm::vec4(-1.0f), av);
        if (ok) return b;
    }
    warn(n, fmt::format("{} of two varying values cannot be held by the material; in1 is used alone", cat));
    return a;
}

InputSignal MtlxNodeReader::mix(const Prim& n, int width, int depth) {
    InputSignal fg = inputOr(n, "fg", width, glm::vec4(0.0f), depth);
    InputSignal bg = inputOr(n, "bg", width, glm::vec4(0.0f), depth);
    const int wm = std::max(1, valueTypeWidth(typeOf(stage_, n, "inputs:mix")));
    InputSignal m = inputOr(n, "mix", wm, glm::vec4(0.0f), depth);
    if (!m.isConstant()) {
        warn(n, "a mix amount that is not a constant is not supported; fg is used");
        return fg;
    }
    const glm::vec4 k = widen(m.value, m.width, width);
    if (fg.isConstant() && bg.isConstant()) return InputSignal::constant(fg.value * k + bg.value * (1.0f - k), width);
    if (glm::all(glm::equal(k, glm::vec4(1.0f)))) return fg;
    if (glm::all(glm::equal(k, glm::vec4(0.0f)))) return bg;
    if (bg.isConstant() && applyAffine(fg, k, bg.value * (1.0f - k))) return fg;
    if (fg.isConstant() && applyAffine(bg, 1.0f - k, fg.value * k)) return bg;
    warn(n, "mixing two varying values cannot be held by the material; the larger share is used");
    return k.x >= 0.5f ? fg : bg;
}

InputSignal MtlxNodeReader::select(const Prim& n, InputSignal in, const std::string& channels, int width) {
    if (in.kind == InputSignal::Kind::Unset) return in;
    std::vector<int> idx;
    for (char c : channels) idx.push_back(channelIndex(c));
    if (idx.empty() || int(idx.size()) != width || std::count(idx.begin(), idx.end(), -1)) {
        warn(n,
             fmt::format("channels \"{}\" do not select {} components; the input keeps its default", channels, width));
        return {};
    }
    if (in.isConstant()) {
        glm::vec4 v(0.0f);
        for (int i = 0; i < width; ++i) v[i] = idx[i] == 4 ? 0.0f : idx[i] == 5 ? 1.0f : in.value[std::min(idx[i], 3)];
        return InputSignal::constant(v, width);
    }
    bool identity = true;
    for (int i = 0; i < width; ++i) identity = identity && idx[i] == i;
    if (identity && in.width >= width) {
        in.width = width;
        return in;
    }
    if (width == 1 && idx[0] < 4 && in.channel < 0 && in.kind == InputSignal::Kind::Texture) {
        in.channel = idx[0];
        in.width = 1;
        return in;
    }
    warn(n, fmt::format("channels \"{}\" reorder a varying value, which the material cannot hold; the input keeps "
                        "its default",
                        channels));
    return {};
}

InputSignal MtlxNodeReader::convert(const Prim& n, InputSignal in, int width) {
    if (in.isConstant()) return InputSignal::constant(widen(in.value, in.width, width), width);
    if (in.kind == InputSignal::Kind::Unset || in.width == width || (in.width >= 3 && width >= 3)) {
        in.width = width;
        return in;
    }
    warn(n, fmt::format("converting a varying {}-component value to {} components is not supported; the input "
                        "keeps its default",
                        in.width, width));
    return {};
}

InputSignal MtlxNodeReader::combine(const Prim& n, int width, int depth) {
    glm::vec4 v(0.0f);
    for (int i = 0; i < width; ++i) {
        InputSignal c = inputOr(n, "in" + std::to_string(i + 1), 1, glm::vec4(0.0f), depth);
        if (!c.isConstant()) {
            warn(n, "combining varying values is not supported; the input keeps its default");
            return {};
        }
        v[i] = c.value.x;
    }
    return InputSignal::constant(v, width);
}

InputSignal MtlxNodeReader::primvar(const Prim& n, const std::string& name, int width, int depth) {
    if (width == 2) {
        InputSignal s;
        s.kind = InputSignal::Kind::Texcoord;
        s.width = 2;
        s.primvar = name;
        return s;
    }
    const bool usdReader = mtlx::categoryOf(shaderId(stage_, n)) == "UsdPrimvarReader";
    InputSignal fallback = inputOr(n, usdReader ? "fallback" : "default", width, glm::vec4(0.0f), depth);
    if (width >= 3 && !name.empty() && fallback.isConstant()) {
        // A colour primvar: the importer gives each bound mesh that primvar as its vertex colour
        // (or this default where the mesh lacks it).
        InputSignal s;
        s.kind = InputSignal::Kind::Primvar;
        s.width = width;
        s.primvar = name;
        s.value = fallback.value;
        return s;
    }
    warn(n,
         fmt::format("primvar \"{}\" ({} components) is not one the renderer reads; its default is used", name, width));
    return fallback;
}

}  // namespace heliograph::usd
