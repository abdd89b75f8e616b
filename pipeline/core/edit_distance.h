// Levenshtein distance, for the "did you mean" of a name nobody knows (a heliograph.json key,
// a scene named by run --only).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace heliograph {

std::size_t editDistance(std::string_view a, std::string_view b);

// The name in `known` nearest to `name` within `maxDistance` edits ("" when none is).
std::string nearestName(const std::string& name, const std::vector<std::string>& known, std::size_t maxDistance = 2);

}  // namespace heliograph
