// References, payloads and relocates (OpenUSD pxr/usd/pcp/primIndex.cpp: _EvalRefOrPayloadArcs,
// _EvalNodePayloads, _EvalUnresolvedPrimPathError, _EvalNodeRelocations, _EvalImpliedRelocations).
#include <fmt/format.h>

#include "formats/usd/pcp_compose_site.h"
#include "formats/usd/pcp_indexer.h"
#include "formats/usd/pcp_path.h"
#include "formats/usd/variable_expression.h"

namespace heliograph::usd::pcp {

namespace {
struct ArcSource {
    Reference ref;         // asset path anchored (resolved), or empty for internal
    std::string authored;  // asset path as authored (expressions evaluated)
    const Layer* layer = nullptr;
};

std::string arcName(bool payload) { return payload ? "payload" : "reference"; }

// The composed references (or payloads) at a node: list ops over the layer stack, asset paths
// evaluated when they are expressions and anchored to the layer that authored them.
std::vector<ArcSource> composeReferences(Indexer& ix, const Node& node, bool payload) {
    const std::string field = payload ? "payload" : "references";
    std::map<std::string, std::string> authoredOf;
    auto map = [&](const Value& v, const Layer& layer) -> std::optional<Value> {
        const Reference* r = v.get<Reference>();
        if (!r) return std::nullopt;
        Reference out = *r;
        std::string authored = r->assetPath;
        if (isVariableExpression(authored)) {
            std::string error;
            authored = evaluateVariableExpression(authored, node.layerStack->expressionVariables, error);
            if (!error.empty())
                ix.error({layer.path, r->line, r->column},
                         fmt::format("error evaluating expression {} for {} at <{}>: {}; the arc is ignored",
                                     r->assetPath, arcName(payload), node.path.str(), error));
            if (authored.empty()) return std::nullopt;  // an expression may choose no layer
        }
        out.assetPath = authored.empty() ? std::string() : ix.inputs.context->resolveAsset(authored, layer);
        authoredOf[out.assetPath + "\n" + out.primPath.str()] = authored;
        return Value(out);
    };
    auto key = [](const Value& v) {
        const Reference* r = v.get<Reference>();
        return r->assetPath + "\n" + r->primPath.str() + "\n" + std::to_string(r->offset) + "\n" +
               std::to_string(r->scale);
    };
    std::vector<ArcSource> out;
    for (auto& item : composeListOp(*node.layerStack, node.path, field, map, key)) {
        const Reference& r = *item.value.get<Reference>();
        out.push_back({r, authoredOf[r.assetPath + "\n" + r.primPath.str()], item.layer});
    }
    return out;
}
}  // namespace

void Indexer::evalReferences(int n, bool payload) {
    if (!ref(n).canContributeSpecs()) return;
    const std::vector<ArcSource> arcs = composeReferences(*this, out.graph.nodes[n], payload);
    if (arcs.empty()) return;
    if (payload) {
        out.graph.hasPayloads = true;
        // Payloads above a sub-root reference's target are always loaded (that index exists only
        // for the reference); otherwise the prim's payload rule decides.
        const bool ancestralOfSubroot = previousFrame &&
                                        (previousFrame->arcToParent->arc == ArcType::Payload ||
                                         previousFrame->arcToParent->arc == ArcType::Reference) &&
                                        !(out.graph.nodes[0].layerStack == previousFrame->requestedStack &&
                                          out.graph.nodes[0].path == previousFrame->requestedPath);
        if (!ancestralOfSubroot && inputs.includePayload && !inputs.includePayload(rootPath)) return;
    }
    for (int arcNum = 0; arcNum < static_cast<int>(arcs.size()); ++arcNum) {
        const ArcSource& a = arcs[arcNum];
        const Node node = out.graph.nodes[n];  // copy: adding arcs grows the node vector
        SourceLocation where{a.layer->path, a.ref.line, a.ref.column};
        const SdfPath& target = a.ref.primPath;
        if (!target.empty() && (!target.isAbsolute() || target.isPropertyPath() || target.hasVariantSelection())) {
            error(where, fmt::format("invalid {} target <{}> (not an absolute prim path); the arc is ignored",
                                     arcName(payload), target.str()));
            continue;
        }
        const LayerStack* stack = node.layerStack;
        const bool internal = a.ref.assetPath.empty();
        if (!internal) {
            std::string why;
            auto layer = inputs.context->openLayer(a.authored, *a.layer, {a.ref.line, a.ref.column}, why);
            if (!layer) {
                error(where, fmt::format("could not open @{}@ for the {} of <{}> ({}); the arc is ignored", a.authored,
                                         arcName(payload), node.path.str(), why));
                continue;
            }
            stack = inputs.context->layerStackFor(layer, node.layerStack->expressionVariables);
        }
        ArcOptions opts;
        SdfPath primPath = target;
        if (primPath.empty()) {
            std::string dp = stack->rootLayer().defaultPrim();
            if (dp.empty() || dp.find_first_of("/.{}") != std::string::npos) {
                error(where, fmt::format("@{}@ has no defaultPrim for the {} of <{}>; the arc is ignored",
                                         stack->rootLayer().path, arcName(payload), node.path.str()));
                primPath = SdfPath::absoluteRoot();  // a placeholder node that contributes nothing
                opts.directNodeShouldContributeSpecs = false;
            } else {
                primPath = SdfPath("/" + dp);
            }
        }
        MapFunction map = mapExpressionForArc(primPath, node);
        if (internal) map = map.addRootIdentity();  // internal references keep the whole namespace
        opts.includeAncestralOpinions = !primPath.isAbsoluteRoot() && !isRootPrimPath(primPath);
        addArc(payload ? ArcType::Payload : ArcType::Reference, n, n, stack, primPath, std::move(map), arcNum, opts,
               where);
    }
}

namespace {
template <class Exists>
bool specUnder(NodeRef node, const Exists& exists) {
    if (exists(node)) return true;
    for (NodeRef c : node.children())
        if (specUnder(c, exists)) return true;
    return false;
}
}  // namespace

void Indexer::evalUnresolvedPrimPath(int n) {
    NodeRef node = ref(n);
    const bool atIntro = node.depthBelowIntroduction() == 0;
    bool found = atIntro
                     ? specUnder(node, [](NodeRef x) { return x.node().hasSpecs; })
                     : specUnder(node, [](NodeRef x) { return hasPrimSpecs(*x.layerStack(), x.pathAtIntroduction()); });
    if (found) return;
    error(node.node().authored, fmt::format("unresolved {}: <{}> is not in @{}@", arcTypeName(node.arc()),
                                            node.pathAtIntroduction().str(), node.layerStack()->rootLayer().path));
}

void Indexer::elideSubtree(int n) {
    if (inputs.cull)
        out.graph.nodes[n].culled = true;
    else
        out.graph.nodes[n].inert = true;
    for (int c : std::vector<int>(out.graph.nodes[n].children)) elideSubtree(c);
}

void Indexer::elideRelocatedSubtrees(int n) {
    for (int c : std::vector<int>(out.graph.nodes[n].children)) {
        if (out.graph.nodes[c].arc == ArcType::Relocate) continue;
        NodeRef child = ref(c);
        if (child.canContributeSpecs() && child.layerStack()->incrementalSourceToTarget.count(child.path())) {
            elideSubtree(c);
            continue;
        }
        elideRelocatedSubtrees(c);
    }
}

void Indexer::evalRelocations(int n) {
    NodeRef node = ref(n);
    if (!node.canContributeSpecs() && node.depthBelowIntroduction() == 0) return;
    const auto& targetToSource = node.layerStack()->incrementalTargetToSource;
    auto it = targetToSource.find(node.path());
    if (it == targetToSource.end()) return;
    const SdfPath source = it->second;
    // Ancestral opinions at the target across other arcs give way to the relocation source;
    // variants may still override a relocated prim.
    for (int c : std::vector<int>(out.graph.nodes[n].children))
        if (out.graph.nodes[c].arc != ArcType::Variant) elideSubtree(c);
    ArcOptions opts;
    opts.directNodeShouldContributeSpecs = false;  // the source site itself speaks only through its arcs
    opts.includeAncestralOpinions = true;
    const LayerStack* stack = node.layerStack();
    int newNode = addArc(ArcType::Relocate, n, n, stack, source, MapFunction::identity(), 0, opts);
    if (newNode < 0) return;
    for (const auto& layer : stack->layers)
        if (const Spec* spec = layer->spec(source))
            error({layer->path, spec->pos.line, spec->pos.column},
                  fmt::format("opinions at <{}>, the source of a relocation, are not allowed and are ignored",
                              source.str()));
    elideRelocatedSubtrees(newNode);
}

void Indexer::evalImpliedRelocations(int n) {
    NodeRef node = ref(n);
    if (node.arc() != ArcType::Relocate || node.node().dueToAncestor) return;
    NodeRef parent = node.parent();
    if (!parent) return;
    NodeRef gp = parent.parent();
    if (!gp) return;
    const SdfPath gpSource = parent.node().mapToParent.mapSourceToTarget(node.path());
    if (gpSource.empty()) return;
    for (NodeRef c : gp.children())
        if (c.path() == gpSource && c.arc() == ArcType::Relocate) return;
    ArcOptions opts;
    opts.directNodeShouldContributeSpecs = false;
    addArc(ArcType::Relocate, gp.index, n, gp.layerStack(), gpSource, MapFunction::identity(), 0, opts);
}

}  // namespace heliograph::usd::pcp
