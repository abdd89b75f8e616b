// Composition: layers -> a Stage of composed prims. Each prim has a prim index computed as
// OpenUSD's Pcp computes it (pcp_prim_index.h: LIVRPS with ancestral, implied and relocated
// arcs, variant selections from anywhere in the index, instancing), and, flattened from it, the
// ordered opinions (layer, spec path), strongest first. Recoverable composition errors (a
// missing layer, a cycle, an unresolved target) drop the arc and become located warnings.
#pragma once

#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "formats/usd/asset_resolver.h"
#include "formats/usd/layer.h"

namespace heliograph::usd {

namespace pcp {
struct PrimIndex;
}

struct StageOptions {
    std::map<std::string, std::string> variantSelections;  // --variant set=sel overrides
    // Variant fallbacks: for a set with no selection, the first of these that the set has
    // (--variant-fallback standin=render,anim). OpenUSD's default is none.
    std::map<std::string, std::vector<std::string>> variantFallbacks;
    // A session layer, stronger than the root layer stack (--session-layer FILE).
    std::string sessionLayer;
    // Layers and textures must resolve inside one of these directories (none: the root layer's,
    // or the package's for .usdz); one outside is an InputError at the arc or attribute that
    // named it.
    std::vector<std::string> assetRoots;
    bool allowOutsideRoot = false;  // --allow-outside-root: read them anyway
    // When set, the stage's only assets (see MemoryAssets); the root layer is a path in it.
    std::shared_ptr<const MemoryAssets> memoryAssets;
    // Which prims load their payloads (by prim path); null loads every payload.
    std::function<bool(const SdfPath&)> loadPayload;
    // Composition semantics. The defaults are Pcp's (permissions, prim relocates, propertyOrder)
    // with instancing on, as a UsdStage has it; `usdMode` drops permissions, legacy prim relocates
    // and propertyOrder (Pcp's USD mode); `legacyRelocates` is PCP_ENABLE_LEGACY_RELOCATES_BEHAVIOR.
    bool usdMode = false;
    bool instancing = true;
    bool legacyRelocates = false;
    // Keep prims whose index has no specs (a relocation target nothing speaks for), as Pcp's
    // testPcpCompositionResults walk lists every composed child name. A UsdStage has no such prims.
    bool keepPrimsWithoutSpecs = false;
};

// One contributing spec: the layer, the spec, its path there, and the prim index node.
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
    std::shared_ptr<const pcp::PrimIndex> index;
    std::vector<Opinion> opinions;  // the prim stack, strongest first
    std::vector<std::string> propertyNames;
    std::vector<std::string> prohibitedChildren;  // names relocation sources made unusable
    bool abstract = false;                        // a class, or below one
    bool instance = false;                        // instanceable with instanceable arcs
};

// A property as composed: the strongest spec holding the asked-for field.
struct PropertyOpinion {
    const Spec* spec = nullptr;
    const Layer* layer = nullptr;
    int node = 0;
    SdfPath path;  // the spec's path in its layer (set by propertyStack)
    explicit operator bool() const { return spec != nullptr; }
};

class Stage {
public:
    // Opens `rootLayer` (usda, usdc, .usd of either kind, .sdf text, or .usdz) and composes it.
    // Throws InputError for input that cannot be composed at all (the root layer, a malformed
    // referenced layer, an asset outside the asset root).
    static std::unique_ptr<Stage> open(const std::string& rootLayer, const StageOptions& options = {});
    ~Stage();

    const std::deque<Prim>& prims() const { return prims_; }
    const Prim& pseudoRoot() const { return prims_.front(); }
    const Prim* find(const SdfPath& path) const;
    const Layer& rootLayer() const { return *rootLayer_; }
    const std::string& upAxis() const { return upAxis_; }
    double metersPerUnit() const { return metersPerUnit_; }
    // Warnings, composition errors among them ("file:line:col: message").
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
    // The property stack of `name` (each contributing property spec, strongest first), as Pcp's
    // property index gathers it: specs of another spec type than the weakest one's, attributes of
    // another value type, and (outside USD mode) opinions stronger than a private one are dropped.
    std::vector<PropertyOpinion> propertyStack(const Prim& prim, const std::string& name) const;
    // Relationship targets or attribute connections, list-ops applied across opinions and
    // translated into the stage namespace (targets that do not map are dropped).
    std::vector<SdfPath> relationshipTargets(const Prim& prim, const std::string& name) const;
    std::vector<SdfPath> connections(const Prim& prim, const std::string& name) const;
    // Translates a path authored in `node`'s namespace into the stage's; empty when it has no
    // counterpart there.
    SdfPath translate(const Prim& prim, int node, const SdfPath& path) const;
    // Resolves an asset-valued attribute against the layer that authored it. Throws InputError
    // (at the attribute) when it resolves outside the asset root.
    std::string resolveAsset(const Value& v, const Layer& authoringLayer) const;

    struct Composer;

private:
    Stage();
    void composeChildren(int parentIdx);
    std::deque<Prim> prims_;
    std::map<SdfPath, int> index_;
    std::shared_ptr<const Layer> rootLayer_;
    std::string upAxis_ = "Y";
    double metersPerUnit_ = 0.01;
    std::vector<std::string> warnings_;
    mutable AssetResolver resolver_;
    StageOptions options_;
    std::unique_ptr<Composer> composer_;
};

// Reads one layer file (or package root): binary crate when its first bytes say PXR-USDC, usda
// text otherwise. Throws InputError.
std::shared_ptr<Layer> readLayer(const std::string& resolvedPath, AssetResolver& resolver);

// Refuses (InputError naming `file`, with a "did you mean") a --variant selection of a set no
// composed prim has, or of a variant its set does not offer.
void checkVariantSelections(const Stage& stage, const std::map<std::string, std::string>& selections,
                            const std::string& file);

}  // namespace heliograph::usd
