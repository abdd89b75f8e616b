// A layer stack (OpenUSD's PcpLayerStack, pxr/usd/pcp/layerStack.cpp): a root layer (and an
// optional session layer) with their sublayers, strongest first, the relocates composed over
// its layers, and its expression variables. Composition errors found while building it are kept
// as diagnostics: a missing sublayer or a sublayer cycle drops that sublayer, as Pcp does.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "formats/usd/layer.h"
#include "formats/usd/pcp_map.h"
#include "pipeline/core/error.h"

namespace heliograph::usd::pcp {

// A recoverable composition error, reported as a warning: where it was authored and what.
struct Diagnostic {
    SourceLocation where;
    std::string message;
};

using RelocatesMap = std::map<SdfPath, SdfPath>;
using VariableMap = std::map<std::string, Value>;

// Opens the layer `authored` names from `anchor` (a layer of the stack being built). Returns
// nullptr and sets `error` when it cannot be opened (Pcp's "could not open asset"); throws
// InputError for input that must stop the run (malformed text, a path outside the asset root).
using LayerOpener = std::function<std::shared_ptr<const Layer>(const std::string& authored, const Layer& anchor,
                                                               TextPos at, std::string& error)>;

struct LayerStack {
    std::shared_ptr<const Layer> root;
    std::shared_ptr<const Layer> session;
    std::vector<std::shared_ptr<const Layer>> layers;  // strongest first: session stack, then root stack
    VariableMap expressionVariables;                   // composed (Pcp's PcpExpressionVariables)
    // Relocates, source to target and back: "incremental" as authored, the others with
    // ancestral relocates followed back to the original source (Pcp_ComputeRelocationsForLayerStack).
    RelocatesMap relocatesSourceToTarget, relocatesTargetToSource;
    RelocatesMap incrementalSourceToTarget, incrementalTargetToSource;
    std::vector<Diagnostic> errors;

    const Layer& rootLayer() const { return *root; }
    bool hasRelocates() const { return !incrementalSourceToTarget.empty(); }
    // The relocates affecting namespace at and below `path`, with a root identity
    // (PcpLayerStack::GetExpressionForRelocatesAtPath).
    const MapFunction& relocatesAt(const SdfPath& path) const;

private:
    mutable std::map<SdfPath, MapFunction> relocatesAtCache_;
};

struct LayerStackOptions {
    bool legacyRelocates = false;  // PCP_ENABLE_LEGACY_RELOCATES_BEHAVIOR
    bool usd = false;              // USD mode: only layer-metadata relocates
};

// Builds the layer stack of `root` (and `session`), with `overrides` (the referencing layer
// stack's variables) composed over the root and session layers' expressionVariables.
std::unique_ptr<LayerStack> buildLayerStack(std::shared_ptr<const Layer> root, std::shared_ptr<const Layer> session,
                                            const VariableMap* overrides, const LayerOpener& open,
                                            const LayerStackOptions& options);

// Fills the relocates maps of `stack` from its layers (pcp_relocates.cpp).
void computeRelocates(LayerStack& stack, const LayerStackOptions& options);

// The value type of relocates fields: a list of (source, target) path tuples, the form the
// parser stores for layer metadata "layerRelocates" and prim metadata "relocates".
std::vector<std::pair<SdfPath, SdfPath>> relocatesPairs(const Value& v);

}  // namespace heliograph::usd::pcp
