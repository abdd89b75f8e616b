// Variable expressions in scene description (OpenUSD's SdfVariableExpression): a string between
// backticks, such as `"./${REF}.sdf"`, evaluated against a layer stack's expressionVariables
// where Pcp allows them (asset paths of references, payloads and sublayers; variant selections).
// The subset read here: string literals ('...' or "...") with ${NAME} substitutions, a bare
// ${NAME}, None, integers, true/false, and the functions if, defined, and, or, not, eq, neq.
#pragma once

#include <map>
#include <string>

#include "formats/usd/value.h"

namespace heliograph::usd {

// Whether `s` is written as an expression (starts and ends with a backtick).
bool isVariableExpression(const std::string& s);

// The expression's value as a string; None gives "". On failure returns "" and sets `error`
// ("Missing ending '}' at character 14", "No value for variable 'X'", ...).
std::string evaluateVariableExpression(const std::string& expression, const std::map<std::string, Value>& variables,
                                       std::string& error);

}  // namespace heliograph::usd
