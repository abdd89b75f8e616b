// Inherits and specializes, and their implied arcs across other arcs (OpenUSD
// pxr/usd/pcp/primIndex.cpp: _AddClassBasedArc(s), _EvalImpliedClassTree, _EvalImpliedClasses,
// _EvalImpliedSpecializes and the specializes propagation helpers).
#include <fmt/format.h>

#include "formats/usd/pcp_compose_site.h"
#include "formats/usd/pcp_indexer.h"
#include "formats/usd/pcp_path.h"

namespace heliograph::usd::pcp {

namespace {
bool sameSite(const Node& a, const Node& b) { return a.layerStack == b.layerStack && a.path == b.path; }

// _DetermineInheritPath: the parent's site mapped back across the class arc, keeping any variant
// selection of the site (variant selections are storage, not namespace).
SdfPath determineInheritPath(const SdfPath& parentPath, const MapFunction& map) {
    if (!parentPath.hasVariantSelection()) return map.mapTargetToSource(parentPath);
    SdfPath varPath = parentPath;
    while (!varPath.empty() && !isVariantSelectionPath(varPath)) varPath = pcp::parentPath(varPath);
    SdfPath mapped = map.mapTargetToSource(parentPath.stripVariantSelections());
    if (mapped.empty()) return mapped;
    return mapped.replacePrefix(varPath.stripVariantSelections(), varPath);
}

bool isImpliedClassBased(const Graph& g, int n) {
    const Node& node = g.nodes[n];
    return isClassBased(node.arc) && node.parent != node.origin;
}

bool inSubtree(const Graph& g, int n, int root) {
    for (int p = n; p >= 0; p = g.nodes[p].parent)
        if (p == root) return true;
    return false;
}
}  // namespace

// _FindMatchingChild
static int findMatchingChild(const Graph& g, int parent, ArcType parentArc, const LayerStack* stack,
                             const SdfPath& path, ArcType arc, const MapFunction& map, int depthBelowIntro) {
    for (int c : g.nodes[parent].children) {
        const Node& child = g.nodes[c];
        if (parentArc == ArcType::Relocate) {
            NodeRef origin{const_cast<Graph*>(&g), child.origin};
            if (child.arc == arc && child.mapToParent == map && origin.depthBelowIntroduction() == depthBelowIntro)
                return c;
        } else if (child.layerStack == stack && child.path == path) {
            return c;
        }
    }
    return -1;
}

int Indexer::addClassBasedArc(ArcType arc, int parent, int origin, const MapFunction& map, int siblingNum,
                              const Node* ignoreIfSameAs, SourceLocation authored) {
    const Node parentNode = out.graph.nodes[parent];
    SdfPath inheritPath = determineInheritPath(parentNode.path, map);
    if (inheritPath.empty()) return -1;  // outside the arc's namespace: not meaningful here
    const ArcType parentArc = FrameIterator{ref(parent), previousFrame}.arc();
    const int originDepth = ref(origin).depthBelowIntroduction();
    if (int child =
            findMatchingChild(out.graph, parent, parentArc, parentNode.layerStack, inheritPath, arc, map, originDepth);
        child >= 0)
        return child;
    ArcOptions opts;
    // An implied class that maps onto the parent itself (or the site it was implied from) is kept
    // as a placeholder so it keeps propagating, but contributes nothing.
    opts.directNodeShouldContributeSpecs =
        inheritPath != parentNode.path &&
        !(ignoreIfSameAs && ignoreIfSameAs->layerStack == parentNode.layerStack && ignoreIfSameAs->path == inheritPath);
    opts.skipDuplicateNodes = opts.directNodeShouldContributeSpecs;
    opts.includeAncestralOpinions = opts.directNodeShouldContributeSpecs && !isRootPrimPath(inheritPath);
    return addArc(arc, parent, origin, parentNode.layerStack, inheritPath, map, siblingNum, opts, std::move(authored));
}

void Indexer::evalClassArcs(int n, ArcType arc) {
    if (!ref(n).canContributeSpecs()) return;
    const Node node = out.graph.nodes[n];
    auto arcs = classArcs(*node.layerStack, node.path, arc == ArcType::Inherit ? "inherits" : "specializes");
    for (int arcNum = 0; arcNum < static_cast<int>(arcs.size()); ++arcNum) {
        const auto& [path, where] = arcs[arcNum];
        if (path.empty()) continue;
        if (path.isPropertyPath() || path.hasVariantSelection() || !path.isAbsolute()) {
            error(where, fmt::format("invalid {} target <{}> (not a prim path); the arc is ignored", arcTypeName(arc),
                                     path.str()));
            continue;
        }
        // A class arc maps the class to the instance; every other path maps to itself.
        MapFunction map = mapExpressionForArc(path, node).addRootIdentity();
        addClassBasedArc(arc, n, n, map, arcNum, nullptr, where);
    }
}

int Indexer::findStartingNodeForImpliedClasses(int n) {
    int start = n;
    while (isClassBased(out.graph.nodes[start].arc)) {
        int cls = -1;
        int instance = classHierarchyInstance(out.graph, start, &cls);
        start = instance;
        if (isClassBased(out.graph.nodes[instance].arc)) {
            SdfPath ancestralClass = ref(instance).pathAtIntroduction();
            if (out.graph.nodes[cls].path.hasPrefix(ancestralClass)) break;
        }
    }
    return start;
}

int Indexer::findStartingNodeForImpliedSpecializes(int n) {
    int found = -1;
    for (int p = n; p > 0; p = out.graph.nodes[p].parent)
        if (out.graph.nodes[p].arc == ArcType::Specialize) found = p;
    return found;
}

void Indexer::evalImpliedClassTree(int dest, int src, const MapFunction& transfer, bool srcIsStartOfTree) {
    // Classes are not propagated to relocates nodes; they go straight to the relocate's parent.
    if (out.graph.nodes[dest].arc == ArcType::Relocate) {
        MapFunction next = out.graph.nodes[dest].mapToParent.addRootIdentity().compose(transfer);
        evalImpliedClassTree(out.graph.nodes[dest].parent, src, next, srcIsStartOfTree);
        addTask({Task::EvalImpliedClasses, dest});
        return;
    }
    for (int srcChild : std::vector<int>(out.graph.nodes[src].children)) {
        const Node child = out.graph.nodes[srcChild];
        if (!isClassBased(child.arc)) continue;
        // Skip the arc that continues the chain dest -> src -> other.
        if (srcIsStartOfTree && isClassBased(out.graph.nodes[src].arc) &&
            ref(src).depthBelowIntroduction() == ref(srcChild).depthBelowIntroduction())
            continue;
        MapFunction destClassFunc = impliedClass(transfer, child.mapToParent);
        int destChild = -1;
        for (int c : out.graph.nodes[dest].children)
            if (out.graph.nodes[c].origin == srcChild && out.graph.nodes[c].mapToParent == destClassFunc) {
                destChild = c;
                break;
            }
        if (destChild < 0)
            destChild = addClassBasedArc(child.arc, dest, srcChild, destClassFunc, child.siblingNum, &child, {});
        if (destChild >= 0 && hasClassBasedChild(out.graph, srcChild)) {
            MapFunction childTransfer = destClassFunc.inverse().compose(transfer.compose(child.mapToParent));
            evalImpliedClassTree(destChild, srcChild, childTransfer, false);
        }
    }
}

void Indexer::evalImpliedClasses(int n) {
    if (out.graph.nodes[n].parent < 0) return;
    if (isPropagatedSpecializesNode(out.graph, n)) return;  // handled from the specializes' origin
    if (!hasClassBasedChild(out.graph, n)) return;
    // Classes cross restricted mappings (a reference maps only its root prim) through a root
    // identity: that is how classes work, not a breach of the reference's encapsulation.
    MapFunction transfer = out.graph.nodes[n].mapToParent.addRootIdentity();
    evalImpliedClassTree(out.graph.nodes[n].parent, n, transfer, true);
}

// ---- specializes --------------------------------------------------------------------------
// Opinions from specializes arcs (and the arcs below them) are weaker than everything else, so
// specializes subtrees are copied to the root of the graph, where strength order puts them last;
// they go back to their origin when new arcs appear below them, so implied arcs can be found.

namespace {
struct Propagated {
    int node = -1;
    bool created = false;
};
}  // namespace

static Propagated propagateNodeToParent(Indexer& ix, int parentNode, int srcNode, bool skipImplied, bool skipExpressed,
                                        const MapFunction& mapToParent, int srcTreeRoot) {
    Graph& g = ix.out.graph;
    Propagated result;
    if (g.nodes[srcNode].parent == parentNode) {
        result.node = srcNode;
        return result;
    }
    const Node src = g.nodes[srcNode];
    result.node = findMatchingChild(g, parentNode, g.nodes[parentNode].arc, src.layerStack, src.path, src.arc,
                                    mapToParent, ix.ref(srcNode).depthBelowIntroduction());
    if (result.node < 0 && (!isImpliedClassBased(g, srcNode) || !inSubtree(g, src.origin, srcTreeRoot))) {
        const int nsDepth = srcNode == srcTreeRoot ? namespaceDepth(g.nodes[parentNode].path) : src.namespaceDepth;
        const int origin = (srcNode == srcTreeRoot || isImpliedClassBased(g, srcNode)) ? srcNode : parentNode;
        ArcOptions opts;
        opts.directNodeShouldContributeSpecs = !(src.inert || src.culled);
        opts.skipImpliedSpecializesCompletedNodes = skipImplied;
        opts.skipTasksForExpressedArcs = skipExpressed;
        result.node = ix.addArc(src.arc, parentNode, origin, src.layerStack, src.path, mapToParent, src.siblingNum,
                                nsDepth, opts, src.authored);
        result.created = result.node >= 0;
    }
    if (result.node >= 0) {
        Node& dst = g.nodes[result.node];
        dst.inert = src.inert || src.culled;
        dst.privatePermission = src.privatePermission;
        dst.restricted = src.restricted;
        g.nodes[srcNode].inert = true;
    } else {
        inertSubtree(g, srcNode);
    }
    return result;
}

static void propagateSpecializesTreeToRoot(Indexer& ix, int parentNode, int srcNode, const MapFunction& mapToParent,
                                           int srcTreeRoot) {
    Propagated p = propagateNodeToParent(ix, parentNode, srcNode, /*skipImplied=*/true, /*skipExpressed=*/false,
                                         mapToParent, srcTreeRoot);
    if (p.node < 0) return;
    for (int child : std::vector<int>(ix.out.graph.nodes[srcNode].children))
        if (ix.out.graph.nodes[child].arc != ArcType::Specialize)
            propagateSpecializesTreeToRoot(ix, p.node, child, ix.out.graph.nodes[child].mapToParent, srcTreeRoot);
}

static void findSpecializesToPropagateToRoot(Indexer& ix, int n) {
    Graph& g = ix.out.graph;
    const int parent = g.nodes[n].parent;
    // A placeholder implied arc under a relocation node carries no opinions.
    if (parent >= 0 && parent != g.nodes[n].origin && g.nodes[parent].arc == ArcType::Relocate &&
        sameSite(g.nodes[parent], g.nodes[n]))
        return;
    if (g.nodes[n].arc == ArcType::Specialize) {
        g.nodes[n].inert = false;
        propagateSpecializesTreeToRoot(ix, 0, n, g.nodes[n].mapToRoot, n);
    }
    for (int child : std::vector<int>(g.nodes[n].children)) findSpecializesToPropagateToRoot(ix, child);
}

static void propagateArcsToOrigin(Indexer& ix, int parentNode, int srcNode, const MapFunction& mapToParent,
                                  int srcTreeRoot) {
    Propagated p = propagateNodeToParent(ix, parentNode, srcNode, /*skipImplied=*/false, /*skipExpressed=*/true,
                                         mapToParent, srcTreeRoot);
    if (p.node < 0) return;
    for (int child : std::vector<int>(ix.out.graph.nodes[srcNode].children))
        propagateArcsToOrigin(ix, p.node, child, ix.out.graph.nodes[child].mapToParent, srcTreeRoot);
}

void Indexer::evalImpliedSpecializes(int n) {
    if (out.graph.nodes[n].parent < 0) return;
    if (isPropagatedSpecializesNode(out.graph, n)) {
        for (int child : std::vector<int>(out.graph.nodes[n].children))
            propagateArcsToOrigin(*this, out.graph.nodes[n].origin, child, out.graph.nodes[child].mapToParent, n);
    } else {
        findSpecializesToPropagateToRoot(*this, n);
    }
}

}  // namespace heliograph::usd::pcp
