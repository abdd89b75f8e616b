// Comparing two layers read from different files of one scene (usda and usdc): every spec, child
// list and field, numbers equal at the precision they were stored with.
#pragma once

#include "formats/usd/layer.h"

#include <string>
#include <vector>

namespace heliograph::test {

// One line per difference ("<path> field 'x': 1 vs 2"); empty when the layers agree.
std::vector<std::string> layerDifferences(const usd::Layer& a, const usd::Layer& b);

// Decodes every value of `layer` (lazy arrays included, inside dictionaries, list ops and time
// samples) and returns how many values it visited. Throws what decoding throws.
std::size_t resolveAllValues(const usd::Layer& layer);

}  // namespace heliograph::test
