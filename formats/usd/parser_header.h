// The first line of a text layer: "#usda VERSION" or the legacy "#sdf 1.4.32".
#pragma once

#include <string>
#include <string_view>

namespace heliograph::usd {

// VERSION is MAJOR.MINOR[.PATCH] (each 0..255, then white space or the end of the line), readable
// when MAJOR is 1 and MINOR at most 1, as OpenUSD's SdfFileVersion / SdfUsdaFileFormat decide (1.1
// added spline tangent algorithms); "#sdf 1.4.32" is the legacy cookie OpenUSD still reads as 1.0.
// Throws InputError "identifier:1:column: ..." otherwise.
void checkUsdaHeader(std::string_view text, const std::string& identifier);

}  // namespace heliograph::usd
