// --variant SET=NAME names a set and a variant the composed stage must have: OpenUSD ignores a
// selection of a set nobody authors (usdview's --variant does too, silently); a command line that
// asks for it is a typo, so it is refused with the sets and variants that do exist.
#include "formats/usd/stage.h"

#include "formats/usd/pcp_compose_site.h"
#include "formats/usd/pcp_prim_index.h"
#include "pipeline/core/edit_distance.h"
#include "pipeline/core/error.h"

#include <fmt/format.h>

#include <map>
#include <set>

namespace heliograph::usd {
namespace {

// Every variant set some composed prim's index authors, with the variants it offers.
std::map<std::string, std::set<std::string>> composedVariantSets(const Stage& stage) {
    std::map<std::string, std::set<std::string>> sets;
    for (const Prim& prim : stage.prims()) {
        if (!prim.index) continue;
        for (const pcp::Node& node : prim.index->graph.nodes) {
            if (!node.layerStack || node.inert) continue;
            for (const std::string& set : pcp::variantSetNames(*node.layerStack, node.path)) {
                auto options = pcp::variantOptions(*node.layerStack, node.path, set);
                sets[set].insert(options.begin(), options.end());
            }
        }
    }
    return sets;
}

std::string didYouMean(const std::string& name, const std::vector<std::string>& known) {
    const std::string near = nearestName(name, known);
    return near.empty() ? "" : "did you mean '" + near + "'? ";
}

std::string listed(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
}

}  // namespace

void checkVariantSelections(const Stage& stage, const std::map<std::string, std::string>& selections,
                            const std::string& file) {
    if (selections.empty()) return;
    const auto sets = composedVariantSets(stage);
    for (const auto& [set, selection] : selections) {
        const std::string flag = fmt::format("--variant {}={}", set, selection);
        auto found = sets.find(set);
        if (found == sets.end()) {
            std::vector<std::string> names;
            for (const auto& [name, _] : sets) names.push_back(name);
            if (names.empty()) throw InputError(file, flag + ": the scene has no variant sets");
            throw InputError(file, fmt::format("{}: no prim has a variant set '{}' ({}variant sets: {})", flag, set,
                                               didYouMean(set, names), listed(names)));
        }
        if (found->second.count(selection)) continue;
        std::vector<std::string> names(found->second.begin(), found->second.end());
        throw InputError(file, fmt::format("{}: variant set '{}' has no variant '{}' ({}variants: {})", flag, set,
                                           selection, didYouMean(selection, names), listed(names)));
    }
}

}  // namespace heliograph::usd
