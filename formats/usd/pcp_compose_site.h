// Composing one field over the layers of a layer stack at one path (OpenUSD's
// pxr/usd/pcp/composeSite.cpp): list ops applied weakest layer first, the strongest opinion of a
// scalar field, child names with their reorder statements.
#pragma once

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "formats/usd/pcp_layer_stack.h"

namespace heliograph::usd::pcp {

// One composed list item and the layer whose opinion contributed it.
struct SourcedItem {
    Value value;
    const Layer* layer = nullptr;
};

// The SdfListOp field `field` at `path`, composed weakest layer first (SdfListOp::ApplyOperations).
// `map` may rewrite an item (anchoring an asset path) or drop it (nullopt); `key` gives items
// their identity.
std::vector<SourcedItem> composeListOp(const LayerStack& stack, const SdfPath& path, const std::string& field,
                                       const std::function<std::optional<Value>(const Value&, const Layer&)>& map,
                                       const std::function<std::string(const Value&)>& key);

bool hasPrimSpecs(const LayerStack& stack, const SdfPath& path);
// The strongest layer's "permission" is private.
bool isPrivate(const LayerStack& stack, const SdfPath& path);
// The strongest selection for `set` at `path` (the layer that holds it in `layer`).
std::optional<std::string> variantSelection(const LayerStack& stack, const SdfPath& path, const std::string& set,
                                            const Layer** layer = nullptr);
// The variant set names at `path` (the variantSets list op).
std::vector<std::string> variantSetNames(const LayerStack& stack, const SdfPath& path);
// The variants of set `set` at `path` in any layer.
std::set<std::string> variantOptions(const LayerStack& stack, const SdfPath& path, const std::string& set);
// The inherits or specializes paths at `path`, with where they were authored.
std::vector<std::pair<SdfPath, SourceLocation>> classArcs(const LayerStack& stack, const SdfPath& path,
                                                          const std::string& field);

// PcpComposeSiteChildNames: appends the children listed in `childrenOf` over the layers
// (weakest first) to `order`, then applies each layer's `orderField` reorder statement.
void composeChildNames(const LayerStack& stack, const SdfPath& path,
                       const std::function<const std::vector<std::string>*(const Spec&)>& childrenOf,
                       const char* orderField, std::vector<std::string>& order, std::set<std::string>& seen);

// SdfApplyListOrdering: moves the items of `order` found in `items` into that order; items
// between them follow the ordered item before them; the rest keep their place at the front.
void applyListOrdering(std::vector<std::string>& items, const std::vector<std::string>& order);

}  // namespace heliograph::usd::pcp
