#include "formats/usd/parser_checks.h"

#include <fmt/format.h>

#include "formats/usd/parser_types.h"

namespace heliograph::usd {

namespace {
bool arrayFits(const std::string& base, int arity, const Value& v) {
    if (auto* l = v.get<List>()) {
        if (l->tuple) return false;
        if (l->items.empty()) return true;
        if (arity > 0) return false;
        for (const auto& item : l->items) {
            std::string s;
            if (base == "dictionary" ? !item.dictionary() : !item.asString(s)) return false;
        }
        return true;
    }
    auto* a = v.get<NumArray>();
    return a && !a->tuple && arity != 0 && a->width == arity;
}

bool scalarFits(const std::string& base, int arity, const Value& v) {
    if (arity == 0) {
        if (base == "dictionary") return v.dictionary() != nullptr;
        if (base == "opaque" || base == "pathExpression") return true;
        return v.get<std::string>() || v.get<Token>() || v.get<AssetPath>();
    }
    if (arity == 1) return v.get<std::int64_t>() || v.get<double>() || v.get<bool>();
    auto* a = v.get<NumArray>();
    return a && a->tuple && a->width == arity;
}
}  // namespace

std::string valueTypeError(const std::string& typeName, const Value& v, const std::string& name) {
    if (v.isNone()) return {};
    bool isArray = typeName.size() > 2 && typeName.compare(typeName.size() - 2, 2, "[]") == 0;
    std::string base = isArray ? typeName.substr(0, typeName.size() - 2) : typeName;
    int arity = numericArity(base);
    if (arity < 0) return {};  // unknown or opaque type: keep whatever was written
    if (isArray ? arrayFits(base, arity, v) : scalarFits(base, arity, v)) return {};
    return fmt::format("wrong value type for '{}': expected {}, got {}", name, typeName, v.typeLabel());
}

}  // namespace heliograph::usd
