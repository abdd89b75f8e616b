#include "formats/usd/parser_types.h"
#include "pipeline/core/edit_distance.h"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

namespace heliograph::usd {

namespace {
// clang-format off
constexpr ValueType kValueTypes[] = {
    {"bool", 1}, {"uchar", 1, IntKind::UChar}, {"int", 1, IntKind::Int}, {"uint", 1, IntKind::UInt},
    {"int64", 1, IntKind::Int64}, {"uint64", 1, IntKind::UInt64}, {"half", 1}, {"float", 1}, {"double", 1},
    {"timecode", 1}, {"string", 0}, {"token", 0}, {"asset", 0},
    {"double2", 2}, {"double3", 3}, {"double4", 4}, {"float2", 2}, {"float3", 3}, {"float4", 4},
    {"half2", 2}, {"half3", 3}, {"half4", 4}, {"int2", 2, IntKind::Int}, {"int3", 3, IntKind::Int},
    {"int4", 4, IntKind::Int},
    {"point3h", 3}, {"point3f", 3}, {"point3d", 3}, {"vector3h", 3}, {"vector3f", 3}, {"vector3d", 3},
    {"normal3h", 3}, {"normal3f", 3}, {"normal3d", 3}, {"color3h", 3}, {"color3f", 3}, {"color3d", 3},
    {"color4h", 4}, {"color4f", 4}, {"color4d", 4}, {"quath", 4}, {"quatf", 4}, {"quatd", 4},
    {"matrix2d", 4}, {"matrix3d", 9}, {"matrix4d", 16}, {"frame4d", 16},
    {"texCoord2h", 2}, {"texCoord2f", 2}, {"texCoord2d", 2}, {"texCoord3h", 3}, {"texCoord3f", 3},
    {"texCoord3d", 3},
    {"opaque", 0, IntKind::None, false}, {"group", 0, IntKind::None, false}, {"pathExpression", 0},
    // Legacy names OpenUSD still registers (and real files still use: Vec3f, PointIndex[], ...).
    {"Vec2i", 2, IntKind::Int}, {"Vec3i", 3, IntKind::Int}, {"Vec4i", 4, IntKind::Int},
    {"Vec2h", 2}, {"Vec2f", 2}, {"Vec2d", 2}, {"Vec3h", 3}, {"Vec3f", 3}, {"Vec3d", 3},
    {"Vec4h", 4}, {"Vec4f", 4}, {"Vec4d", 4}, {"Point", 3}, {"PointFloat", 3}, {"Normal", 3},
    {"NormalFloat", 3}, {"Vector", 3}, {"VectorFloat", 3}, {"Color", 3}, {"ColorFloat", 3},
    {"Quath", 4}, {"Quatf", 4}, {"Quatd", 4}, {"Matrix2d", 4}, {"Matrix3d", 9}, {"Matrix4d", 16},
    {"Frame", 16}, {"Transform", 16}, {"PointIndex", 1, IntKind::Int}, {"EdgeIndex", 1, IntKind::Int},
    {"FaceIndex", 1, IntKind::Int},
    // Only as the type of a dictionary entry (customData = { dictionary d = { ... } }).
    {"dictionary", 0, IntKind::None, false, true},
};
// clang-format on

}  // namespace

const ValueType* findValueType(std::string_view base) {
    for (const auto& t : kValueTypes)
        if (t.name == base) return &t;
    return nullptr;
}

int numericArity(std::string_view base) {
    const ValueType* t = findValueType(base);
    return t ? t->arity : -1;
}

std::string unknownTypeMessage(const std::string& typeName, bool inDictionary) {
    std::string base = typeName.substr(0, typeName.find('['));
    std::string_view best;
    std::size_t bestDistance = 3;
    for (const auto& t : kValueTypes) {
        if ((t.dictionaryOnly && !inDictionary) || (typeName.size() > base.size() && !t.arrays)) continue;
        std::size_t d = editDistance(base, t.name);
        if (d < bestDistance) bestDistance = d, best = t.name;
    }
    std::string m = fmt::format("unknown value type '{}'", typeName);
    if (!best.empty()) m += fmt::format(" (did you mean '{}{}'?)", best, typeName.size() > base.size() ? "[]" : "");
    return m;
}

}  // namespace heliograph::usd
