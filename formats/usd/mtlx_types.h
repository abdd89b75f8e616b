// MaterialX's data types as USD sees them (OpenUSD's UsdMtlxGetUsdType / UsdMtlxGetUsdValue):
// the Sdf value type of each MaterialX type, values parsed from MaterialX value strings, and the
// names MaterialX gives nodes and their nodedefs.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "formats/usd/value.h"

namespace heliograph::usd::mtlx {

// The Sdf value type name of a MaterialX type ("color3" -> "color3f", "filename" -> "asset",
// "vector3" -> "float3"); shader-semantic types (surfaceshader, material, ...) and types USD
// has no spelling for are "token".
std::string usdTypeName(std::string_view mtlxType);
// Components of a numeric MaterialX type (float 1, color3 3, matrix44 16), 0 for the others.
int componentCount(std::string_view mtlxType);

// A MaterialX value string as the layer stores it: numbers and tuples split on ',' and ' '
// (MaterialX's array separators), booleans "true"/"false", filenames as asset paths, strings
// as strings. nullopt when the string does not parse as the type (e.g. "1,2" for a color3).
std::optional<Value> parseValue(std::string_view mtlxType, std::string_view text);

// A MaterialX element name as a valid USD prim or property name: a namespace's ':' becomes
// "__" (as usdMtlx does), any other character outside [A-Za-z0-9_] becomes '_', and a leading
// digit gets a '_' in front.
std::string usdName(std::string_view mtlxName);

// The standard library nodedef a node of `category` with output `type` is an instance of, as
// MaterialX names them: "ND_<category>_<type>", with the "FA" suffix of the float-operand
// variants of the math nodes, "ND_<category>_<from>_<to>" for convert and swizzle, and the
// shading models' own names (ND_standard_surface_surfaceshader, ...). `secondOperandType` is
// the type of in2 (math nodes) or of `in` (convert, swizzle, extract).
std::string nodeDefName(std::string_view category, std::string_view type, std::string_view secondOperandType);

// The category a nodedef name belongs to, for the node categories the shading reader knows
// ("ND_multiply_color3FA" -> "multiply", "ND_open_pbr_surface_surfaceshader" ->
// "open_pbr_surface"); empty for other names.
std::string categoryOf(std::string_view nodeDefName);

}  // namespace heliograph::usd::mtlx
