// Integer literals of integer-typed values: OpenUSD's text parser converts each number with a
// checked numeric cast and refuses what does not fit the declared type (int, uint, uchar, int64,
// uint64 and their tuples and arrays), or what is not an integer at all (1.5, 2e3, inf).
#pragma once

#include <string>
#include <string_view>

#include "formats/usd/parser_types.h"

namespace heliograph::usd {

// Empty when `literal` (a number token's text, or "inf"/"nan") is a valid literal of `kind`;
// else the message, naming the value `name` of type `typeName`.
std::string integerLiteralError(std::string_view literal, IntKind kind, const std::string& name,
                                const std::string& typeName);

}  // namespace heliograph::usd
