// usda text → Layer (grammar: OU pxr/usd/sdf/textFileFormat.yy, subset in usd-subset.md).
#pragma once

#include "formats/usd/layer.h"

#include <memory>
#include <string>
#include <string_view>

namespace heliograph::usd {

// Deepest nesting of prims, variant blocks and values the parser accepts; deeper input is an
// InputError instead of a stack overflow.
constexpr int kMaxNestingDepth = 512;

// Parses a whole usda layer. `identifier` names the layer in diagnostics and becomes Layer::path.
// Throws InputError "identifier:line:column: message" on malformed input.
std::shared_ptr<Layer> parseUsda(std::string_view text, const std::string& identifier);

}  // namespace heliograph::usd
