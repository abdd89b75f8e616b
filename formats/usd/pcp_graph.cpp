#include "formats/usd/pcp_graph.h"

#include <algorithm>
#include <functional>

#include "formats/usd/pcp_path.h"

namespace heliograph::usd::pcp {

const char* arcTypeName(ArcType a) {
    switch (a) {
        case ArcType::Root:
            return "root";
        case ArcType::Inherit:
            return "inherit";
        case ArcType::Variant:
            return "variant";
        case ArcType::Relocate:
            return "relocate";
        case ArcType::Reference:
            return "reference";
        case ArcType::Payload:
            return "payload";
        case ArcType::Specialize:
            return "specialize";
    }
    return "";
}

int NodeRef::depthBelowIntroduction() const {
    NodeRef p = parent();
    if (!p) return 0;
    return namespaceDepth(p.path()) - node().namespaceDepth;
}

SdfPath NodeRef::pathAtIntroduction() const {
    SdfPath p = path();
    for (int d = depthBelowIntroduction(); d > 0; --d) {
        while (isVariantSelectionPath(p)) p = parentPath(p);
        p = parentPath(p);
    }
    return p;
}

NodeRef NodeRef::originRoot() const {
    NodeRef n = *this;
    while (n.origin() && n.origin() != n.parent()) n = n.origin();
    return n;
}

std::vector<NodeRef> NodeRef::children() const {
    std::vector<NodeRef> out;
    for (int c : node().children) out.push_back({graph, c});
    return out;
}

bool NodeRef::hasTransitiveDirectDependency() const {
    for (NodeRef n = *this; n && !n.isRoot(); n = n.parent())
        if (!n.node().dueToAncestor) return true;
    return false;
}

namespace {
// Pre-order search below `node` for a or b: -1 if a comes first, 1 if b, 0 if neither.
int originIsStronger(const Graph& g, int node, int a, int b) {
    if (node == a) return -1;
    if (node == b) return 1;
    for (int c : g.nodes[node].children)
        if (int r = originIsStronger(g, c, a, b)) return r;
    return 0;
}

std::pair<int, int> originRootAndDistance(const Graph& g, int n) {
    int distance = 0;
    while (g.nodes[n].origin != g.nodes[n].parent) {
        n = g.nodes[n].origin;
        ++distance;
    }
    return {n, distance};
}

bool nested(const Graph& g, int a, int b) {
    for (int n = a; n >= 0; n = g.nodes[n].parent)
        if (n == b) return true;
    for (int n = b; n >= 0; n = g.nodes[n].parent)
        if (n == a) return true;
    return false;
}

int depthBelowIntro(const Graph& g, int n) {
    int p = g.nodes[n].parent;
    return p < 0 ? 0 : namespaceDepth(g.nodes[p].path) - g.nodes[n].namespaceDepth;
}

// Pcp_FindStartingNodeOfClassHierarchy: the instance node a chain of class arcs hangs from.
int classHierarchyInstance(const Graph& g, int n) {
    const int depth = depthBelowIntro(g, n);
    int instance = n;
    while (isClassBased(g.nodes[instance].arc) && depthBelowIntro(g, instance) == depth)
        instance = g.nodes[instance].parent;
    return instance;
}

int namespaceDepthForClassHierarchy(const Graph& g, int n) {
    int instance = classHierarchyInstance(g, n);
    while (g.nodes[instance].arc == ArcType::Relocate) instance = g.nodes[instance].parent;
    return g.nodes[instance].namespaceDepth;
}

bool sameSite(const Node& a, const Node& b) { return a.layerStack == b.layerStack && a.path == b.path; }

int compareSpecializes(const Graph& g, int a, int b) {
    const Node& na = g.nodes[a];
    const Node& nb = g.nodes[b];
    auto [aRoot, aDist] = originRootAndDistance(g, a);
    auto [bRoot, bDist] = originRootAndDistance(g, b);
    if (!nested(g, aRoot, bRoot)) {
        if (na.namespaceDepth != nb.namespaceDepth) return na.namespaceDepth > nb.namespaceDepth ? -1 : 1;
    }
    const bool aAuthored = na.origin == na.parent;
    const bool bAuthored = nb.origin == nb.parent;
    if (na.origin == nb.origin) {
        if (!aAuthored && !bAuthored) {
            bool aImplied = !sameSite(na, g.nodes[na.origin]);
            bool bImplied = !sameSite(nb, g.nodes[nb.origin]);
            if (aImplied != bImplied) return aImplied ? -1 : 1;
            return 0;
        }
    } else {
        if (aRoot != bRoot) return originIsStronger(g, 0, aRoot, bRoot);
        int aDepth = aAuthored ? 0 : namespaceDepthForClassHierarchy(g, na.origin);
        int bDepth = bAuthored ? 0 : namespaceDepthForClassHierarchy(g, nb.origin);
        if (aDepth != bDepth) return aDepth < bDepth ? -1 : 1;
        if (aDist != bDist) return aDist > bDist ? -1 : 1;
        const LayerStack* rootStack = g.nodes[0].layerStack;
        if (na.layerStack == rootStack && nb.layerStack == rootStack && !aAuthored && !bAuthored) {
            bool aImplied = !sameSite(na, g.nodes[na.origin]);
            bool bImplied = !sameSite(nb, g.nodes[nb.origin]);
            if (aImplied != bImplied) return aImplied ? -1 : 1;
        }
        return originIsStronger(g, 0, na.origin, nb.origin);
    }
    return 2;  // fall through to the sibling number
}
}  // namespace

int compareSiblingStrength(const Graph& g, int a, int b) {
    if (a == b) return 0;
    const Node& na = g.nodes[a];
    const Node& nb = g.nodes[b];
    if (na.arc != nb.arc) return na.arc < nb.arc ? -1 : 1;
    if (na.arc == ArcType::Specialize) {
        int r = compareSpecializes(g, a, b);
        if (r != 2) return r;
    } else {
        if (na.namespaceDepth != nb.namespaceDepth) return na.namespaceDepth > nb.namespaceDepth ? -1 : 1;
        if (na.origin != nb.origin) {
            int r = originIsStronger(g, 0, na.origin, nb.origin);
            if (r) return r;
        }
    }
    if (na.siblingNum != nb.siblingNum) return na.siblingNum < nb.siblingNum ? -1 : 1;
    return 0;
}

int compareNodeStrength(const Graph& g, int a, int b) {
    if (a == b) return 0;
    std::vector<int> pa, pb;
    for (int n = a; n >= 0; n = g.nodes[n].parent) pa.push_back(n);
    for (int n = b; n >= 0; n = g.nodes[n].parent) pb.push_back(n);
    std::reverse(pa.begin(), pa.end());
    std::reverse(pb.begin(), pb.end());
    std::size_t i = 0;
    while (i < pa.size() && i < pb.size() && pa[i] == pb[i]) ++i;
    if (i == pa.size()) return -1;  // a is an ancestor of b
    if (i == pb.size()) return 1;
    return compareSiblingStrength(g, pa[i], pb[i]);
}

static int placeChild(Graph& g, int parent, int child) {
    auto& kids = g.nodes[parent].children;
    auto pos = kids.begin();
    while (pos != kids.end() && compareSiblingStrength(g, child, *pos) >= 0) ++pos;
    kids.insert(pos, child);
    return child;
}

int insertChild(Graph& g, int parent, Node child) {
    child.parent = parent;
    child.mapToRoot = g.nodes[parent].mapToRoot.compose(child.mapToParent);
    child.children.clear();
    g.nodes.push_back(std::move(child));
    return placeChild(g, parent, static_cast<int>(g.nodes.size()) - 1);
}

int insertSubgraph(Graph& g, int parent, const Graph& sub, const Node& arc) {
    const int base = static_cast<int>(g.nodes.size());
    for (const Node& n : sub.nodes) {
        Node copy = n;
        if (copy.parent >= 0) copy.parent += base;
        if (copy.origin >= 0) copy.origin += base;
        for (int& c : copy.children) c += base;
        g.nodes.push_back(std::move(copy));
    }
    Node& root = g.nodes[base];
    root.arc = arc.arc;
    root.parent = parent;
    root.origin = arc.origin;
    root.namespaceDepth = arc.namespaceDepth;
    root.siblingNum = arc.siblingNum;
    root.mapToParent = arc.mapToParent;
    root.mapToRoot = g.nodes[parent].mapToRoot.compose(arc.mapToParent);
    root.authored = arc.authored;
    const MapFunction rootMap = root.mapToRoot;
    for (int i = base + 1; i < static_cast<int>(g.nodes.size()); ++i)
        g.nodes[i].mapToRoot = rootMap.compose(g.nodes[i].mapToRoot);
    if (sub.hasPayloads) g.hasPayloads = true;
    return placeChild(g, parent, base);
}

std::vector<int> strengthOrder(const Graph& g) {
    std::vector<int> order;
    std::function<void(int)> visit = [&](int n) {
        order.push_back(n);
        for (int c : g.nodes[n].children) visit(c);
    };
    if (!g.nodes.empty()) visit(0);
    return order;
}

Graph finalized(Graph&& g) {
    const int count = static_cast<int>(g.nodes.size());
    // Culled nodes that are the origin of a kept node stay, with their parents
    // (_ComputeEraseCulledNodeIndexMapping).
    std::vector<char> erase(count);
    for (int i = 0; i < count; ++i) erase[i] = g.nodes[i].culled;
    for (int i = 0; i < count; ++i) {
        if (g.nodes[i].origin < 0) continue;
        bool keepRest = false;
        for (int n = i;; n = g.nodes[n].origin) {
            if (!erase[n])
                keepRest = true;
            else if (keepRest)
                for (int p = n; p >= 0 && erase[p]; p = g.nodes[p].parent) erase[p] = 0;
            if (g.nodes[n].origin == g.nodes[n].parent) break;
        }
    }
    std::vector<int> order = strengthOrder(g);
    std::vector<int> newIndex(count, -1);
    Graph out;
    out.usd = g.usd;
    out.instanceable = g.instanceable;
    out.hasPayloads = g.hasPayloads;
    out.nodes.reserve(count);
    // Moved, not copied: a node holds its path, two map functions and where its arc was
    // authored, and copying every kept node of every prim's index was a fifth of composing
    // a deep reference chain (issue 17 item 5).
    for (int n : order)
        if (!erase[n]) {
            newIndex[n] = static_cast<int>(out.nodes.size());
            out.nodes.push_back(std::move(g.nodes[n]));
        }
    for (Node& n : out.nodes) {
        if (n.origin >= 0) n.origin = newIndex[n.origin] >= 0 ? newIndex[n.origin] : newIndex[n.parent];
        if (n.parent >= 0) n.parent = newIndex[n.parent];
        std::vector<int> kids;
        for (int c : n.children)
            if (newIndex[c] >= 0) kids.push_back(newIndex[c]);
        n.children = std::move(kids);
    }
    return out;
}

}  // namespace heliograph::usd::pcp
