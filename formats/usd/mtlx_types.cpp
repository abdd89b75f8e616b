#include "formats/usd/mtlx_types.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <vector>

namespace heliograph::usd::mtlx {

namespace {
struct TypeRow {
    std::string_view mtlx;
    std::string_view usd;
    int components;
};
// UsdMtlxGetUsdType's table.
constexpr std::array<TypeRow, 22> kTypes{{
    {"boolean", "bool", 1},           {"integer", "int", 1},           {"float", "float", 1},
    {"color3", "color3f", 3},         {"color4", "color4f", 4},        {"vector2", "float2", 2},
    {"vector3", "float3", 3},         {"vector4", "float4", 4},        {"matrix33", "matrix3d", 9},
    {"matrix44", "matrix4d", 16},     {"string", "string", 0},         {"filename", "asset", 0},
    {"geomname", "string", 0},        {"integerarray", "int[]", 1},    {"floatarray", "float[]", 1},
    {"color3array", "color3f[]", 3},  {"color4array", "color4f[]", 4}, {"vector2array", "float2[]", 2},
    {"vector3array", "float3[]", 3},  {"vector4array", "float4[]", 4}, {"stringarray", "string[]", 0},
    {"geomnamearray", "string[]", 0},
}};

const TypeRow* findType(std::string_view t) {
    for (const TypeRow& r : kTypes)
        if (r.mtlx == t) return &r;
    return nullptr;
}

bool isArrayType(std::string_view t) { return t.size() > 5 && t.substr(t.size() - 5) == "array"; }

std::vector<std::string_view> splitValues(std::string_view text) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() &&
               (text[i] == ',' || text[i] == ' ' || text[i] == '\t' || text[i] == '\n' || text[i] == '\r'))
            ++i;
        std::size_t j = i;
        while (j < text.size() && text[j] != ',' && text[j] != ' ' && text[j] != '\t' && text[j] != '\n' &&
               text[j] != '\r')
            ++j;
        if (j > i) out.push_back(text.substr(i, j - i));
        i = j;
    }
    return out;
}

bool parseNumber(std::string_view s, bool integer, double& out) {
    if (integer) {
        long long v = 0;
        auto r = std::from_chars(s.data(), s.data() + s.size(), v);
        if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return false;
        out = double(v);
        return true;
    }
    auto r = std::from_chars(s.data(), s.data() + s.size(), out);
    return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(out);
}

// The categories the shading reader interprets, longest first so "gltf_pbr" is not read as
// "gltf" and "open_pbr_surface" not as "open".
constexpr std::array<std::string_view, 37> kCategories{{
    "UsdPrimvarReader",
    "UsdPreviewSurface",
    "open_pbr_surface",
    "standard_surface",
    "gltf_colorimage",
    "gltf_normalmap",
    "geompropvalue",
    "gltf_image",
    "surfacematerial",
    "tiledimage",
    "normalmap",
    "separate2",
    "separate3",
    "separate4",
    "UsdUVTexture",
    "texcoord",
    "constant",
    "multiply",
    "subtract",
    "combine2",
    "combine3",
    "combine4",
    "gltf_pbr",
    "place2d",
    "extract",
    "convert",
    "swizzle",
    "divide",
    "invert",
    "image",
    "clamp",
    "power",
    "mix",
    "add",
    "dot",
    "max",
    "min",
}};
}  // namespace

std::string usdTypeName(std::string_view mtlxType) {
    const TypeRow* r = findType(mtlxType);
    return r ? std::string(r->usd) : std::string("token");
}

int componentCount(std::string_view mtlxType) {
    const TypeRow* r = findType(mtlxType);
    return r && !isArrayType(mtlxType) && r->mtlx != "string" ? r->components : 0;
}

std::optional<Value> parseValue(std::string_view type, std::string_view text) {
    const TypeRow* row = findType(type);
    if (!row) return Value(Token{std::string(text)});
    if (type == "string" || type == "geomname") return Value(std::string(text));
    if (type == "filename") return Value(AssetPath{std::string(text)});
    if (type == "stringarray" || type == "geomnamearray") {
        List list;
        for (std::string_view part : splitValues(text)) list.items.push_back(Value(std::string(part)));
        return Value(std::move(list));
    }
    std::vector<std::string_view> parts = splitValues(text);
    if (type == "boolean") {
        if (parts.size() != 1 || (parts[0] != "true" && parts[0] != "false")) return std::nullopt;
        return Value(parts[0] == "true");
    }
    const bool integer = type == "integer" || type == "integerarray";
    const bool array = isArrayType(type);
    const int width = row->components;
    if (!array && int(parts.size()) != width) return std::nullopt;
    if (array && parts.size() % std::size_t(width) != 0) return std::nullopt;
    NumArray a;
    a.width = width;
    a.tuple = !array && width > 1;
    a.integral = integer;
    for (std::string_view p : parts) {
        double d;
        if (!parseNumber(p, integer, d)) return std::nullopt;
        a.data.push_back(d);
    }
    if (type == "integer") return Value(std::int64_t(a.data[0]));
    if (type == "float") return Value(a.data[0]);
    return Value(std::move(a));
}

std::string usdName(std::string_view name) {
    std::string out;
    for (std::size_t i = 0; i < name.size(); ++i) {
        char c = name[i];
        if (c == ':')
            out += "__";
        else if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')
            out += c;
        else
            out += '_';
    }
    if (out.empty() || (out[0] >= '0' && out[0] <= '9')) out.insert(out.begin(), '_');
    return out;
}

std::string nodeDefName(std::string_view category, std::string_view type, std::string_view operand) {
    const std::string cat(category), t(type), op(operand);
    if (type == "surfaceshader" || type == "displacementshader" || type == "volumeshader" || type == "material")
        return category == "gltf_pbr" ? "ND_gltf_pbr_surfaceshader" : "ND_" + cat + "_" + t;
    if (category == "convert" || category == "swizzle") return "ND_" + cat + "_" + (op.empty() ? t : op) + "_" + t;
    if (category == "extract") return "ND_" + cat + "_" + (op.empty() ? t : op);
    const bool mathFA = category == "multiply" || category == "add" || category == "subtract" || category == "divide" ||
                        category == "max" || category == "min" || category == "power" || category == "clamp";
    if (mathFA && op == "float" && type != "float") return "ND_" + cat + "_" + t + "FA";
    if (category == "mix" && op == "float" && type != "float") return "ND_" + cat + "_" + t;
    if (category == "mix" && !op.empty() && op == type && type != "float") return "ND_" + cat + "_" + t + "_" + t;
    if (category == "normalmap") return "ND_normalmap";
    return "ND_" + cat + "_" + t;
}

std::string categoryOf(std::string_view id) {
    std::string_view rest = id;
    if (rest.substr(0, 3) == "ND_")
        rest.remove_prefix(3);
    else
        return std::string(id == "UsdPreviewSurface" || id == "UsdUVTexture" ? id : std::string_view());
    std::string_view best;
    for (std::string_view c : kCategories)
        if (rest.substr(0, c.size()) == c && (rest.size() == c.size() || rest[c.size()] == '_') &&
            c.size() > best.size())
            best = c;
    return std::string(best);
}

}  // namespace heliograph::usd::mtlx
