// The prim index graph (OpenUSD's PcpPrimIndex_Graph and PcpNodeRef, pxr/usd/pcp/): one node per
// site (layer stack + path) that may contribute opinions, linked by arcs; each node's children
// are kept in strength order (strengthOrdering.cpp), so a pre-order walk is strongest first.
#pragma once

#include <vector>

#include "formats/usd/pcp_layer_stack.h"
#include "formats/usd/pcp_map.h"

namespace heliograph::usd::pcp {

// LIVRPS, strongest first (the enum order is the strength order, as PcpArcType's).
enum class ArcType { Root, Inherit, Variant, Relocate, Reference, Payload, Specialize };
inline bool isClassBased(ArcType a) { return a == ArcType::Inherit || a == ArcType::Specialize; }
const char* arcTypeName(ArcType a);

struct Node {
    const LayerStack* layerStack = nullptr;
    SdfPath path;  // site path; may carry variant selections
    ArcType arc = ArcType::Root;
    int parent = -1;
    int origin = -1;         // the node this arc was implied or propagated from (== parent when authored)
    int namespaceDepth = 0;  // prim-name depth of the parent when the arc was added
    int siblingNum = 0;      // position of the arc in its list at the origin
    MapFunction mapToParent = MapFunction::identity();
    MapFunction mapToRoot = MapFunction::identity();
    std::vector<int> children;  // strongest first
    bool hasSpecs = false;
    bool inert = false;       // placeholder: contributes no opinions
    bool culled = false;      // no opinions in the subtree: dropped when finalised
    bool restricted = false;  // permission denied
    bool dueToAncestor = false;
    bool privatePermission = false;
    SourceLocation authored;  // where the arc was authored (empty for the root and implied arcs)
};

struct Graph {
    std::vector<Node> nodes;  // nodes[0] is the root
    bool usd = false;
    bool instanceable = false;
    bool hasPayloads = false;
};

// A node of a graph under construction (graphs of recursive sub-indexes are separate).
struct NodeRef {
    Graph* graph = nullptr;
    int index = -1;

    explicit operator bool() const { return graph && index >= 0; }
    bool operator==(const NodeRef& o) const { return graph == o.graph && index == o.index; }
    bool operator!=(const NodeRef& o) const { return !(*this == o); }
    Node& node() const { return graph->nodes[index]; }
    NodeRef parent() const { return {graph, node().parent}; }
    NodeRef origin() const { return {graph, node().origin}; }
    NodeRef root() const { return {graph, 0}; }
    ArcType arc() const { return node().arc; }
    const SdfPath& path() const { return node().path; }
    const LayerStack* layerStack() const { return node().layerStack; }
    bool isRoot() const { return index == 0; }
    bool isInert() const { return node().inert || node().culled; }
    bool canContributeSpecs() const {
        const Node& n = node();
        return !(n.inert || n.culled) && (!n.restricted || graph->usd);
    }
    int depthBelowIntroduction() const;
    SdfPath pathAtIntroduction() const;
    NodeRef originRoot() const;
    std::vector<NodeRef> children() const;
    // True for this node or any ancestor below the root that was not due to an ancestor
    // (PcpNodeRef::HasTransitiveDirectDependency).
    bool hasTransitiveDirectDependency() const;
};

// Adds `child` under `parent` in strength order; returns its index.
int insertChild(Graph& graph, int parent, Node child);
// Copies `subgraph` under `parent`, its root taking the arc fields of `arc`; returns its index.
int insertSubgraph(Graph& graph, int parent, const Graph& subgraph, const Node& arc);
// PcpCompareSiblingNodeStrength / PcpCompareNodeStrength: -1 when a is stronger.
int compareSiblingStrength(const Graph& graph, int a, int b);
int compareNodeStrength(const Graph& graph, int a, int b);
// Nodes in strength order (pre-order walk).
std::vector<int> strengthOrder(const Graph& graph);
// The graph in strength order without its culled nodes (PcpPrimIndex_Graph::Finalize).
Graph finalized(Graph&& graph);  // consumes `graph`

}  // namespace heliograph::usd::pcp
