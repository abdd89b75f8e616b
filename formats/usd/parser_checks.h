// Does a parsed value have the shape its declared type needs (OpenUSD's text parser refuses
// `float3 x = 1`, `token t = 2`, `int[] a = (1, 2)`)?
#pragma once

#include <string>

#include "formats/usd/value.h"

namespace heliograph::usd {

// Empty when `v` fits `typeName` (or the type's values are not checked: opaque, pathExpression);
// else "wrong value type for 'name': expected T, got U".
std::string valueTypeError(const std::string& typeName, const Value& v, const std::string& name);

}  // namespace heliograph::usd
