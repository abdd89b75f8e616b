// Child and property names of a prim index (OpenUSD pxr/usd/pcp/primIndex.cpp:
// _ComposePrimChildNamesAtNode, ComputePrimChildNames, ComputePrimPropertyNames): composed
// weakest node first, applying each layer stack's relocates (renames, moves out, moves in) and
// each layer's reorder statements.
#include <map>

#include "formats/usd/pcp_compose_site.h"
#include "formats/usd/pcp_indexer.h"
#include "formats/usd/pcp_path.h"

namespace heliograph::usd::pcp {

namespace {
struct NameSet {
    std::vector<std::string>& order;
    std::set<std::string>& seen;
    std::set<std::string>& prohibited;
};

void childNamesAtNode(NodeRef node, NameSet& names) {
    const LayerStack& stack = *node.layerStack();
    const SdfPath& path = node.path();
    if (stack.hasRelocates()) {
        std::set<std::string> add, remove;
        std::map<std::string, std::string> replace;
        for (const auto& [from, to] : stack.incrementalSourceToTarget) {
            if (parentPath(from) != path) continue;
            if (!to.empty() && parentPath(to) == path)
                replace[from.name()] = to.name();
            else
                remove.insert(from.name());
            names.prohibited.insert(from.name());
        }
        for (const auto& [to, from] : stack.incrementalTargetToSource)
            if (parentPath(to) == path && parentPath(from) != path && !names.seen.count(to.name()))
                add.insert(to.name());
        if (!replace.empty() || !remove.empty()) {
            std::vector<std::string> kept;
            for (const auto& n : names.order) {
                if (auto r = replace.find(n); r != replace.end()) {
                    names.seen.erase(n);
                    // A child of the new name across a weaker arc is silently shadowed.
                    if (names.seen.insert(r->second).second) kept.push_back(r->second);
                } else if (!remove.count(n)) {
                    kept.push_back(n);
                } else {
                    names.seen.erase(n);
                }
            }
            names.order.swap(kept);
        }
        for (const auto& n : add) {  // relocated here: in name order, before reorder statements
            names.order.push_back(n);
            names.seen.insert(n);
        }
    }
    if (node.canContributeSpecs())
        composeChildNames(
            stack, path, [](const Spec& s) { return &s.primChildren; }, "primOrder", names.order, names.seen);
}

void childNames(NodeRef node, NameSet& names) {
    if (node.node().culled) return;
    auto kids = node.children();
    for (auto it = kids.rbegin(); it != kids.rend(); ++it) childNames(*it, names);
    childNamesAtNode(node, names);
}

bool instanceableNode(NodeRef n) {
    return n.node().hasSpecs && n.canContributeSpecs() && n.hasTransitiveDirectDependency();  // cheap tests first
}

// Under an instance only instanceable nodes name children: the instance's local opinions do not.
void instanceChildNames(NodeRef node, NameSet& names) {
    if (node.node().culled) return;
    auto kids = node.children();
    for (auto it = kids.rbegin(); it != kids.rend(); ++it) instanceChildNames(*it, names);
    if (!node.isRoot() && instanceableNode(node)) childNamesAtNode(node, names);
}

void propertyNames(NodeRef node, bool usd, std::vector<std::string>& order, std::set<std::string>& seen) {
    if (node.node().culled) return;
    auto kids = node.children();
    for (auto it = kids.rbegin(); it != kids.rend(); ++it) propertyNames(*it, usd, order, seen);
    if (node.canContributeSpecs())
        composeChildNames(
            *node.layerStack(), node.path(), [](const Spec& s) { return &s.properties; },
            usd ? nullptr : "propertyOrder", order, seen);
}
}  // namespace

void primChildNames(const PrimIndex& index, std::vector<std::string>& order, std::set<std::string>& prohibited) {
    if (index.graph.nodes.empty()) return;
    std::set<std::string> seen(order.begin(), order.end());
    NameSet names{order, seen, prohibited};
    NodeRef root{const_cast<Graph*>(&index.graph), 0};
    if (index.graph.instanceable)
        instanceChildNames(root, names);
    else
        childNames(root, names);
    if (!prohibited.empty())
        order.erase(
            std::remove_if(order.begin(), order.end(), [&](const std::string& n) { return prohibited.count(n) > 0; }),
            order.end());
}

std::vector<std::string> primPropertyNames(const PrimIndex& index) {
    std::vector<std::string> order;
    std::set<std::string> seen;
    if (!index.graph.nodes.empty()) propertyNames({const_cast<Graph*>(&index.graph), 0}, index.graph.usd, order, seen);
    return order;
}

}  // namespace heliograph::usd::pcp
