// A Layer written out as usda text that parseUsda reads back to the same layer: the text form of a
// crate layer, for the crate-versus-text benchmark and the round-trip test. Test code, not a
// product: it writes what the shared files hold and skips what the usda parser cannot read
// (relocates), listing those fields in `skipped`.
#pragma once

#include "formats/usd/layer.h"

#include <string>
#include <vector>

namespace heliograph::test {

struct UsdaText {
    std::string text;
    std::vector<std::string> skipped;  // "<path> field" for each field left out
};

UsdaText writeUsda(const usd::Layer& layer);

}  // namespace heliograph::test
