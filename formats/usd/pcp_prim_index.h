// Prim indexing (OpenUSD's PcpComputePrimIndex, pxr/usd/pcp/primIndex.cpp): the graph of every
// site that contributes opinions to one prim, built by evaluating arcs as tasks in Pcp's
// priority order (relocates, references, payloads, inherits, specializes, variants), with
// ancestral arcs taken over from the parent prim's index, implied inherits and specializes
// carried across arcs, and recoverable errors kept as diagnostics (the offending arc dropped).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "formats/usd/pcp_graph.h"

namespace heliograph::usd::pcp {

struct PrimIndex {
    Graph graph;  // finalised: strength order, culled nodes removed
    std::vector<Diagnostic> errors;
    // The prim stack: (node, layer index in its layer stack), strongest first.
    std::vector<std::pair<int, int>> primStack;
    bool hasSpecs() const { return !primStack.empty(); }
};

// What prim indexing asks of its owner: layer stacks for referenced layers (shared, keyed by
// root layer and expression variables), the root layer stack, and the finished index of a prim
// in the root layer stack (the parent whose graph a child starts from).
class IndexContext {
public:
    virtual ~IndexContext() = default;
    virtual const LayerStack* rootLayerStack() = 0;
    virtual const LayerStack* layerStackFor(const std::shared_ptr<const Layer>& root, const VariableMap& overrides) = 0;
    // Opens `authored` as written in `anchor`; nullptr and `error` when it cannot.
    virtual std::shared_ptr<const Layer> openLayer(const std::string& authored, const Layer& anchor, TextPos at,
                                                   std::string& error) = 0;
    // The identifier `authored` resolves to from `anchor` (the identity of a reference).
    virtual std::string resolveAsset(const std::string& authored, const Layer& anchor) = 0;
    virtual const PrimIndex* cachedIndex(const SdfPath& path) = 0;
};

using VariantFallbacks = std::map<std::string, std::vector<std::string>>;

struct IndexInputs {
    IndexContext* context = nullptr;
    VariantFallbacks variantFallbacks;
    // Selections that win over every authored one (--variant set=sel).
    std::map<std::string, std::string> variantSelections;
    // Whether the payloads of the prim at this path are loaded (null: all are).
    std::function<bool(const SdfPath&)> includePayload;
    bool usd = false;        // USD mode: no permissions, no propertyOrder
    bool cull = true;        // drop nodes that can contribute nothing
    bool instancing = true;  // honour instanceable (Pcp does only in USD mode unless overridden)
};

PrimIndex computePrimIndex(const SdfPath& path, const IndexInputs& inputs);

// PcpPrimIndex::ComputePrimChildNames: the composed child names (prohibited ones removed) and
// the names relocation sources make unusable.
void primChildNames(const PrimIndex& index, std::vector<std::string>& names, std::set<std::string>& prohibited);
// PcpPrimIndex::ComputePrimPropertyNames.
std::vector<std::string> primPropertyNames(const PrimIndex& index);

}  // namespace heliograph::usd::pcp
