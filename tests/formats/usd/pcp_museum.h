// OpenUSD's Pcp composition museum (shared/assets/usd/openusd/pcp_museum): reading a case's
// recorded results (baseline/compositionResults_*.txt, as testPcpCompositionResults.py prints
// them) and describing a Stage the same way, so the two can be compared prim by prim.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "formats/usd/stage.h"

namespace heliograph::test {

struct MuseumPrim {
    std::string path;
    std::vector<std::pair<std::string, std::string>> primStack;  // (layer label, spec path)
    std::map<std::string, std::string> variantSelections;
    std::vector<std::string> childNames;
    std::vector<std::string> prohibitedChildNames;
    std::vector<std::string> propertyNames;
    // By property path ("/A.x"), sorted as the script prints them.
    std::map<std::string, std::vector<std::pair<std::string, std::string>>> propertyStacks;
    std::map<std::string, std::vector<std::string>> relationshipTargets;   // non-empty ones
    std::map<std::string, std::vector<std::string>> attributeConnections;  // non-empty ones
};

struct MuseumResults {
    std::string rootLayer;     // as loaded, relative to the case directory ("Case/root.sdf")
    std::string sessionLayer;  // "" when none
    std::vector<MuseumPrim> prims;
};

MuseumResults readMuseumBaseline(const std::filesystem::path& file);

// Walks `stage` as testPcpCompositionResults does (pre-order from the pseudo-root's children);
// layers are labelled relative to the root layer's directory.
MuseumResults describeForMuseum(const usd::Stage& stage);

// The first difference between the two in what the issue compares (prim paths, prim stacks,
// child names, prohibited names, property names, variant selections), or "" when they agree.
// With `properties`, property stacks, relationship targets and attribute connections too.
std::string firstDifference(const MuseumResults& expected, const MuseumResults& actual, bool properties = true);

// The results as the baseline files print them (for diffing by hand).
std::string formatMuseumResults(const MuseumResults& r);

}  // namespace heliograph::test
