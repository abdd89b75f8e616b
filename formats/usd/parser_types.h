// The value types a usda layer may declare: OpenUSD's Sdf value type registry (standard and
// legacy names, pxr/usd/sdf/schema.cpp), and the "did you mean" for names it does not know.
#pragma once

#include <string>
#include <string_view>

namespace heliograph::usd {

// For integer types: which range every literal must fit.
enum class IntKind { None, UChar, Int, UInt, Int64, UInt64 };

struct ValueType {
    std::string_view name;
    int arity;  // numbers per element; 0: not numeric
    IntKind ints = IntKind::None;
    bool arrays = true;           // has a T[] form
    bool dictionaryOnly = false;  // only as a dictionary entry's type
};

// The registered type named `base` (no "[]"), or nullptr.
const ValueType* findValueType(std::string_view base);

// Number of numbers per element of a known value type, 0 for non-numeric, -1 for unknown types.
int numericArity(std::string_view base);

// "unknown value type 'flaot' (did you mean 'float'?)": the registered name nearest to
// `typeName` (within two edits) that may appear where it was written.
std::string unknownTypeMessage(const std::string& typeName, bool inDictionary);

}  // namespace heliograph::usd
