// Variant sets and selections (OpenUSD pxr/usd/pcp/primIndex.cpp: _EvalNodeVariantSets,
// _EvalNodeAuthoredVariant, _EvalNodeFallbackVariant, _ComposeVariantSelection). A selection
// is looked for in every node added so far, strongest first, across the recursive indexes of
// sub-root arcs; each new variant arc may author selections, so sets without one are retried.
#include <fmt/format.h>

#include "formats/usd/pcp_compose_site.h"
#include "formats/usd/pcp_indexer.h"
#include "formats/usd/pcp_path.h"
#include "formats/usd/variable_expression.h"

namespace heliograph::usd::pcp {

namespace {
SdfPath stripTrailingVariants(SdfPath p) {
    while (isVariantSelectionPath(p)) p = parentPath(p);
    return p;
}

// PcpComposeSiteVariantSelection: the strongest layer's selection; an expression that fails to
// evaluate is reported and the next weaker opinion is used.
bool composeSiteSelection(Indexer& ix, const LayerStack& stack, const SdfPath& path, const std::string& set,
                          std::string& sel) {
    for (const auto& layer : stack.layers) {
        const Spec* spec = layer->spec(path);
        const Value* v = spec ? spec->field("variantSelection") : nullptr;
        const Dictionary* d = v ? v->dictionary() : nullptr;
        const Value* s = d ? d->find(set) : nullptr;
        std::string str;
        if (!s || !s->asString(str)) continue;
        if (isVariableExpression(str)) {
            std::string error;
            std::string evaluated = evaluateVariableExpression(str, stack.expressionVariables, error);
            if (!error.empty()) {
                auto pos = spec->fieldPos.find("variantSelection");
                TextPos at = pos != spec->fieldPos.end() ? pos->second : spec->pos;
                ix.error({layer->path, at.line, at.column},
                         fmt::format("error evaluating expression {} for variant at <{}>: {}; the selection is ignored",
                                     str, path.str(), error));
                continue;
            }
            str = evaluated;
        }
        sel = str;
        return true;
    }
    return false;
}

bool selectionForNode(Indexer& ix, NodeRef node, const SdfPath& pathInNode, const std::string& set, std::string& sel) {
    if (!node.canContributeSpecs()) return false;
    SdfPath site = pathInNode;
    if (node.arc() == ArcType::Variant)
        site = pathInNode.replacePrefix(node.path().stripVariantSelections(), node.path());
    return composeSiteSelection(ix, *node.layerStack(), site, set, sel);
}

// A variant node that already chose for this set at this prim (_FindPriorVariantSelection).
bool findPriorSelection(NodeRef node, const SdfPath& pathInRoot, int depth, const std::string& set, std::string& sel) {
    if (node.arc() == ArcType::Variant && node.depthBelowIntroduction() == depth) {
        const SdfPath atIntro = node.pathAtIntroduction();
        auto [nodeSet, nodeSel] = variantSelection(atIntro);
        if (nodeSet == set) {
            const SdfPath pathInNode = node.node().mapToRoot.mapTargetToSource(pathInRoot);
            if (pathInNode.empty()) return false;
            if (stripTrailingVariants(atIntro) == pathInNode) {
                sel = nodeSel;
                return true;
            }
        }
    }
    for (NodeRef c : node.children())
        if (findPriorSelection(c, pathInRoot, depth, set, sel)) return true;
    return false;
}

struct FrameAndChild {
    StackFrame* frame;
    NodeRef child;
};

bool selectionAcrossFrames(Indexer& ix, NodeRef node, const SdfPath& pathInNode, const std::string& set,
                           std::string& sel, std::vector<FrameAndChild>& frames) {
    if (selectionForNode(ix, node, pathInNode, set, sel)) return true;
    if (!frames.empty() && node == frames.back().frame->parentNode) {
        FrameAndChild next = frames.back();
        frames.pop_back();
        SdfPath inChild = next.frame->arcToParent->mapToParent.mapTargetToSource(pathInNode);
        return !inChild.empty() && selectionAcrossFrames(ix, next.child, inChild, set, sel, frames);
    }
    for (NodeRef c : node.children()) {
        SdfPath inChild = c.node().mapToParent.mapTargetToSource(pathInNode);
        if (!inChild.empty() && selectionAcrossFrames(ix, c, inChild, set, sel, frames)) return true;
    }
    return false;
}

bool toRoot(NodeRef& node, SdfPath& path) {
    if (node.isRoot()) return true;
    path = node.node().mapToRoot.mapSourceToTarget(path);
    node = node.root();
    return !path.empty();
}

std::string chooseFallback(const std::string& set, const std::set<std::string>& options,
                           const VariantFallbacks& fallbacks) {
    auto it = fallbacks.find(set);
    if (it == fallbacks.end()) return {};
    for (const auto& f : it->second)
        if (options.count(f)) return f;
    return {};
}
}  // namespace

static std::string composeSelection(Indexer& ix, NodeRef node, const std::string& set) {
    std::string sel;
    NodeRef root = node;
    SdfPath pathInRoot = node.path().stripVariantSelections();
    toRoot(root, pathInRoot);
    if (findPriorSelection(root, pathInRoot, ix.ancestorRecursionDepth, set, sel)) return sel;
    std::vector<FrameAndChild> frames;
    for (StackFrame* f = ix.previousFrame; f; f = f->previous) {
        SdfPath inPrev = f->arcToParent->mapToParent.mapSourceToTarget(pathInRoot);
        NodeRef prevRoot = f->parentNode;
        if (inPrev.empty() || !toRoot(prevRoot, inPrev)) break;
        if (findPriorSelection(prevRoot, inPrev, ix.ancestorRecursionDepth, set, sel)) return sel;
        frames.push_back({f, root});
        root = prevRoot;
        pathInRoot = inPrev;
    }
    sel.clear();
    selectionAcrossFrames(ix, root, pathInRoot, set, sel, frames);
    return sel;
}

static void addVariantArc(Indexer& ix, int n, const std::string& set, int setNum, const std::string& sel) {
    const Node& node = ix.out.graph.nodes[n];
    SdfPath varPath = node.path.appendVariantSelection(set, sel);
    // Variants do not remap namespace: the site carries the selection, the map is the identity.
    if (ix.addArc(ArcType::Variant, n, n, node.layerStack, varPath, MapFunction::identity(), setNum, ArcOptions{}) >= 0)
        ix.retryVariantTasks();  // the variant may author selections for sets still waiting
}

void Indexer::evalVariantSets(int n) {
    if (!ref(n).canContributeSpecs()) return;
    const Node& node = out.graph.nodes[n];
    std::vector<std::string> sets = variantSetNames(*node.layerStack, node.path);
    for (int i = 0; i < static_cast<int>(sets.size()); ++i) addTask({Task::EvalNodeVariantAuthored, n, sets[i], i});
}

void Indexer::evalVariantAuthored(int n, const std::string& set, int setNum) {
    if (!ref(n).canContributeSpecs()) return;
    const Node& node = out.graph.nodes[n];
    std::string fallback =
        chooseFallback(set, variantOptions(*node.layerStack, node.path, set), inputs.variantFallbacks);
    auto forced = inputs.variantSelections.find(set);
    std::string sel = forced != inputs.variantSelections.end() ? forced->second : composeSelection(*this, ref(n), set);
    if (sel.empty() && !fallback.empty()) {
        addTask({Task::EvalNodeVariantFallback, n, set, setNum});
        return;
    }
    if (sel.empty()) {
        addTask({Task::EvalNodeVariantNoneFound, n, set, setNum});
        return;
    }
    addVariantArc(*this, n, set, setNum, sel);
}

void Indexer::evalVariantFallback(int n, const std::string& set, int setNum) {
    if (!ref(n).canContributeSpecs()) return;
    const Node& node = out.graph.nodes[n];
    std::string sel = chooseFallback(set, variantOptions(*node.layerStack, node.path, set), inputs.variantFallbacks);
    if (sel.empty()) {
        addTask({Task::EvalNodeVariantNoneFound, n, set, setNum});
        return;
    }
    addVariantArc(*this, n, set, setNum, sel);
}

}  // namespace heliograph::usd::pcp
