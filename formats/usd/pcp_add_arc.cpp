// Adding one arc to a prim index (OpenUSD pxr/usd/pcp/primIndex.cpp: _CheckForCycle, _AddArc,
// _NodeCanBeCulled): cycles and duplicate sites are refused, arcs to a sub-root prim bring that
// prim's ancestral opinions (a recursive index), and nodes that can contribute nothing are culled.
#include <fmt/format.h>

#include "formats/usd/pcp_compose_site.h"
#include "formats/usd/pcp_indexer.h"
#include "formats/usd/pcp_path.h"

namespace heliograph::usd::pcp {

namespace {
// Pcp's node index is 15 bits wide; an arc past that is a capacity error and is dropped.
constexpr std::size_t kMaxNodesPerIndex = 32767;

bool ancestorCycle(const LayerStack* a, const SdfPath& pa, const LayerStack* b, const SdfPath& pb) {
    return a == b && (pa.hasPrefix(pb) || pb.hasPrefix(pa));
}

bool cycleInGraph(NodeRef node, const LayerStack* stack, const SdfPath& path) {
    for (NodeRef n = node; n; n = n.parent())
        if (ancestorCycle(n.layerStack(), n.path(), stack, path)) return true;
    return false;
}

// The path `path` (of the graph being built in `it`) will have once that graph joins the outer one.
SdfPath pathInOuterFrame(const FrameIterator& it, const SdfPath& path) {
    if (!it.frame) return path;
    const SdfPath& requested = it.frame->requestedPath;
    const SdfPath& current = it.node.root().path();
    return current == path ? requested : requested.replacePrefix(current, path);
}

std::string site(const LayerStack* stack, const SdfPath& path) {
    return fmt::format("@{}@<{}>", stack->rootLayer().path, path.str());
}

// A node of a sub-root arc's index that would bring opinions from the source of a relocation in
// its own layer stack ("salted earth"); OpenUSD 24 refuses such arcs. Relocate nodes, and what
// hangs below them, stand at sources by design.
std::string prohibitedSource(const Graph& g, ArcType arc) {
    std::vector<char> underRelocate(g.nodes.size(), 0);
    for (int n : strengthOrder(g)) {
        const Node& node = g.nodes[n];
        bool below = node.parent >= 0 && underRelocate[node.parent];
        underRelocate[n] = below || node.arc == ArcType::Relocate || (n == 0 && arc == ArcType::Relocate);
        if (underRelocate[n] || !node.hasSpecs || node.inert || node.culled || !node.layerStack->hasRelocates())
            continue;
        const SdfPath p = node.path.stripVariantSelections();
        for (const auto& [source, target] : node.layerStack->incrementalSourceToTarget)
            if (p.hasPrefix(source))
                return fmt::format("<{}> is a prohibited child of its parent, the source of a relocation at {}",
                                   p.str(), site(node.layerStack, source));
    }
    return {};
}

bool nodeCanBeCulled(NodeRef node, const LayerStack* rootStack) {
    const Node& n = node.node();
    if (n.culled) return true;
    if (node.isRoot()) return false;
    if (node.depthBelowIntroduction() == 0) return false;  // arcs stay discoverable
    if (n.arc == ArcType::Inherit && n.layerStack == rootStack) {
        NodeRef origin = node.origin() == node.parent() ? node : node.originRoot();
        if (!isRootPrimPath(origin.pathAtIntroduction())) return false;
    }
    for (int c : n.children)
        if (!node.graph->nodes[c].culled) return false;
    return !(n.hasSpecs && node.canContributeSpecs());
}
}  // namespace

void cullSubtreesWithNoOpinions(Graph& g, int n, const LayerStack* rootStack) {
    for (int c : g.nodes[n].children) {
        if (g.nodes[c].arc == ArcType::Specialize) continue;  // kept in both places (see Pcp)
        cullSubtreesWithNoOpinions(g, c, rootStack);
    }
    if (nodeCanBeCulled({&g, n}, rootStack)) g.nodes[n].culled = true;
}

int Indexer::addArc(ArcType arc, int parent, int origin, const LayerStack* stack, const SdfPath& path, MapFunction map,
                    int siblingNum, ArcOptions opts, SourceLocation authored) {
    return addArc(arc, parent, origin, stack, path, std::move(map), siblingNum,
                  namespaceDepth(out.graph.nodes[parent].path), opts, std::move(authored));
}

int Indexer::addArc(ArcType arc, int parent, int origin, const LayerStack* stack, const SdfPath& path, MapFunction map,
                    int siblingNum, int nsDepth, ArcOptions opts, SourceLocation authored) {
    // Cycles (_CheckForCycle). Implied class arcs under a relocate are placeholders, not cycles;
    // variant arcs only select a branch of storage.
    bool checkCycle = arc != ArcType::Variant;
    if (checkCycle && isClassBased(arc) && parent != origin) {
        FrameIterator j{ref(parent), previousFrame};
        while (j.node && isClassBased(j.arc())) j.next();
        if (j.node && j.arc() == ArcType::Relocate) checkCycle = false;
    }
    if (checkCycle) {
        SdfPath childPath = path;
        for (FrameIterator it{ref(parent), previousFrame}; it.node; it.nextFrame()) {
            if (cycleInGraph(it.node, stack, childPath)) {
                error(authored,
                      fmt::format("composition cycle: the {} to {} from {} reaches itself; the arc is ignored",
                                  arcTypeName(arc), site(stack, path),
                                  site(out.graph.nodes[parent].layerStack, out.graph.nodes[parent].path)));
                return -1;
            }
            childPath = pathInOuterFrame(it, childPath);
        }
    }
    if (previousFrame) opts.skipDuplicateNodes |= previousFrame->skipDuplicateNodes;
    if (opts.skipDuplicateNodes) {
        SdfPath inFrame = path;
        for (FrameIterator it{ref(parent), previousFrame}; it.node; it.nextFrame()) {
            for (const Node& n : it.node.graph->nodes)
                if (!(n.inert || n.culled) && n.layerStack == stack && n.path == inFrame) return -1;
            inFrame = pathInOuterFrame(it, inFrame);
        }
    }
    // Opinions at or below a relocation source are not allowed ("salted earth"): an arc that
    // targets such a prim is refused (OpenUSD 24: "CANNOT reference ... a prohibited child").
    if (opts.directNodeShouldContributeSpecs && opts.includeAncestralOpinions && stack->hasRelocates()) {
        for (const RelocatesMap* m : {&stack->incrementalSourceToTarget, &stack->relocatesSourceToTarget})
            for (const auto& [source, target] : *m)
                if (path.hasPrefix(source)) {
                    error(authored, fmt::format("the {} to {} targets a prohibited child: opinions at the source of a "
                                                "relocation ({}) are not allowed; the arc is ignored",
                                                arcTypeName(arc), site(stack, path), site(stack, source)));
                    return -1;
                }
    }

    Node arcNode;
    arcNode.layerStack = stack;
    arcNode.path = path;
    arcNode.arc = arc;
    arcNode.origin = origin;
    arcNode.namespaceDepth = nsDepth;
    arcNode.siblingNum = siblingNum;
    arcNode.mapToParent = std::move(map);
    arcNode.authored = authored;

    auto overCapacity = [&](std::size_t adding) {
        if (out.graph.nodes.size() + adding < kMaxNodesPerIndex) return false;
        if (!capacityReported) {
            capacityReported = true;
            error(authored, fmt::format("the prim index of <{}> exceeds {} arcs; further arcs are ignored",
                                        rootPath.str(), kMaxNodesPerIndex));
        }
        return true;
    };
    int newNode;
    if (!opts.includeAncestralOpinions) {
        if (overCapacity(1)) return -1;
        arcNode.inert = !opts.directNodeShouldContributeSpecs;
        arcNode.hasSpecs = hasPrimSpecs(*stack, path);
        if (!arcNode.inert && arcNode.hasSpecs && !inputs.usd) arcNode.privatePermission = isPrivate(*stack, path);
        newNode = insertChild(out.graph, parent, std::move(arcNode));
    } else {
        // A sub-root target: index it in its own layer stack first, so the arcs of its
        // ancestors come along; variants and implied specializes wait for the whole index.
        StackFrame frame{stack, path, ref(parent), &arcNode, previousFrame, opts.skipDuplicateNodes};
        IndexOutputs child;
        buildPrimIndex(stack, path, rootStack, rootPath, ancestorRecursionDepth, /*evaluateImpliedSpecializes=*/false,
                       /*evaluateVariants=*/false, opts.directNodeShouldContributeSpecs, &frame, inputs, child);
        out.errors.insert(out.errors.end(), child.errors.begin(), child.errors.end());
        if (std::string why = prohibitedSource(child.graph, arc); !why.empty()) {
            error(authored, fmt::format("{} {} {}: {}; the arc is ignored",
                                        site(out.graph.nodes[parent].layerStack, out.graph.nodes[parent].path),
                                        arc == ArcType::Relocate ? "cannot be relocated from" : "cannot target",
                                        site(stack, path), why));
            return -1;
        }
        if (overCapacity(child.graph.nodes.size())) return -1;
        newNode = insertSubgraph(out.graph, parent, child.graph, arcNode);
    }

    if (inputs.cull) {
        if (nodeCanBeCulled(ref(newNode), rootStack)) {
            out.graph.nodes[newNode].culled = true;
        } else {
            for (int p = parent; p >= 0 && out.graph.nodes[p].culled; p = out.graph.nodes[p].parent)
                out.graph.nodes[p].culled = false;
        }
    }
    opts.skipTasksForExpressedArcs |= opts.includeAncestralOpinions;
    addTasksForNode(newNode, opts.skipTasksForExpressedArcs, opts.skipImpliedSpecializesCompletedNodes);

    if (out.graph.nodes[newNode].privatePermission) {
        error(authored,
              fmt::format("the {} from {} targets the private prim {}; it is ignored", arcTypeName(arc),
                          site(out.graph.nodes[parent].layerStack, out.graph.nodes[parent].path), site(stack, path)));
        inertSubtree(out.graph, newNode);
    }
    // An unresolved default target: kept as a placeholder only.
    if (out.graph.nodes[newNode].path.isAbsoluteRoot()) inertSubtree(out.graph, newNode);
    return newNode;
}

}  // namespace heliograph::usd::pcp
