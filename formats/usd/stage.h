// Composition: layers → a Stage of composed prims (a small Pcp). Each prim keeps its prim index
// (a tree of nodes: root layer stack, inherits, variants, references, payloads, specializes)
// and, flattened from it, the ordered opinions (layer, spec path), strongest first.
#pragma once

#include "formats/usd/asset_resolver.h"
#include "formats/usd/layer.h"

#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace heliograph::usd {

struct StageOptions {
    std::map<std::string, std::string> variantSelections;  // --variant set=sel overrides
    // Layers and textures must resolve inside this directory (default: the root layer's, or the
    // package's for .usdz); one outside is an InputError at the arc or attribute that named it.
    std::string assetRoot;
    bool allowOutsideRoot = false;  // --allow-outside-root: read them anyway
};

// A layer with its sublayers, strongest first.
struct LayerStack {
    std::vector<std::shared_ptr<const Layer>> layers;
    const Layer& root() const { return *layers.front(); }
};

// LIVRPS: arcs of a smaller type are stronger (Root = local opinions).
enum class ArcType { Root = 0, Inherit, Variant, Reference, Payload, Specialize };

struct PrimNode {
    const LayerStack* layerStack = nullptr;
    SdfPath path;  // site path in layerStack (may carry variant selections)
    ArcType arc = ArcType::Root;
    int parent = -1;
    // Translates paths of this node's namespace into the parent's (both without variant
    // selections); empty source = identity.
    SdfPath mapSource, mapTarget;
    int introDepth = 0;     // namespace depth of the prim that authored the arc
    int siblingOrder = 0;
    std::vector<int> children;
    bool arcsDone = false;
    bool variantsDone = false;
};

struct Opinion {
    const Layer* layer = nullptr;
    const Spec* spec = nullptr;
    SdfPath path;
    int node = 0;
};

struct Prim {
    SdfPath path;
    std::string name;
    std::string typeName;
    Specifier specifier = Specifier::Over;
    int parent = -1;  // index into Stage::prims(); -1 for the pseudo-root
    std::vector<int> children;
    std::vector<PrimNode> nodes;
    std::vector<int> strengthOrder;  // node indices, strongest first
    std::vector<Opinion> opinions;   // strongest first
    std::vector<std::string> propertyNames;
    bool abstract = false;  // a class, or below one
};

// A property as composed: the strongest spec holding the asked-for field.
struct PropertyOpinion {
    const Spec* spec = nullptr;
    const Layer* layer = nullptr;
    int node = 0;
    explicit operator bool() const { return spec != nullptr; }
};

class Stage {
public:
    // Opens `rootLayer` (usda, usdc, .usd of either kind, or .usdz) and composes it. Throws InputError.
    static std::unique_ptr<Stage> open(const std::string& rootLayer, const StageOptions& options = {});

    const std::deque<Prim>& prims() const { return prims_; }
    const Prim& pseudoRoot() const { return prims_.front(); }
    const Prim* find(const SdfPath& path) const;
    const Layer& rootLayer() const { return *rootLayer_; }
    const std::string& upAxis() const { return upAxis_; }
    double metersPerUnit() const { return metersPerUnit_; }
    const std::vector<std::string>& warnings() const { return warnings_; }
    AssetResolver& resolver() const { return resolver_; }

    // Prim metadata: the strongest opinion's field (active, kind, instanceable, ...).
    const Value* primField(const Prim& prim, const std::string& field) const;
    // The strongest spec of property `name` that has `field`.
    PropertyOpinion propertyOpinion(const Prim& prim, const std::string& name, const std::string& field) const;
    // Value of attribute `name`: the strongest opinion with a default or timeSamples. Within it the
    // default wins when authored, else the sample at the earliest time (we compose one static
    // frame). nullptr when unauthored or blocked with None. `typeName` gets the declared type.
    const Value* attribute(const Prim& prim, const std::string& name, std::string* typeName = nullptr,
                           const Layer** layer = nullptr) const;
    // Metadata of a property (interpolation, elementSize, colorSpace, ...).
    const Value* propertyField(const Prim& prim, const std::string& name, const std::string& field) const;
    bool hasProperty(const Prim& prim, const std::string& name) const;
    // Relationship targets or attribute connections, list-ops applied across opinions and
    // translated into the stage namespace.
    std::vector<SdfPath> relationshipTargets(const Prim& prim, const std::string& name) const;
    std::vector<SdfPath> connections(const Prim& prim, const std::string& name) const;
    // Translates a path authored in `node`'s namespace into the stage's.
    SdfPath translate(const Prim& prim, int node, const SdfPath& path) const;
    // Resolves an asset-valued attribute against the layer that authored it. Throws InputError
    // (at the attribute) when it resolves outside the asset root.
    std::string resolveAsset(const Value& v, const Layer& authoringLayer) const;

private:
    struct Impl;
    friend struct Impl;
    std::deque<Prim> prims_;
    std::map<SdfPath, int> index_;
    std::map<std::string, std::shared_ptr<const Layer>> layers_;
    std::map<std::string, std::unique_ptr<LayerStack>> layerStacks_;
    std::shared_ptr<const Layer> rootLayer_;
    std::string upAxis_ = "Y";
    double metersPerUnit_ = 0.01;
    std::vector<std::string> warnings_;
    mutable AssetResolver resolver_;
    StageOptions options_;
};

// Reads one layer file (or package root): binary crate when its first bytes say PXR-USDC, usda
// text otherwise. Throws InputError.
std::shared_ptr<Layer> readLayer(const std::string& resolvedPath, AssetResolver& resolver);

}  // namespace heliograph::usd
