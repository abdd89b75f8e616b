// Prim indexing: the task loop, adding arcs, and starting a prim's index from its parent's
// (OpenUSD pxr/usd/pcp/primIndex.cpp: Pcp_PrimIndexer, _AddArc, _BuildInitialPrimIndexFromAncestor,
// Pcp_BuildPrimIndex, PcpComputePrimIndex).
#include <fmt/format.h>

#include <algorithm>

#include "formats/usd/pcp_compose_site.h"
#include "formats/usd/pcp_indexer.h"
#include "formats/usd/pcp_path.h"

namespace heliograph::usd::pcp {

namespace {
// Which arc fields a node's specs author (_ScanArcs).
enum ArcFlags { kInherits = 1, kVariants = 2, kReferences = 4, kPayloads = 8, kSpecializes = 16 };

int scanArcs(const Node& n) {
    int mask = 0;
    for (const auto& layer : n.layerStack->layers) {
        const Spec* spec = layer->spec(n.path);
        if (!spec) continue;
        if (spec->field("inherits")) mask |= kInherits;
        if (spec->field("variantSetNames")) mask |= kVariants;
        if (spec->field("references")) mask |= kReferences;
        if (spec->field("payload")) mask |= kPayloads;
        if (spec->field("specializes")) mask |= kSpecializes;
    }
    return mask;
}

}  // namespace

MapFunction mapExpressionForArc(const SdfPath& source, const Node& target) {
    const SdfPath targetPath = target.path.stripVariantSelections();
    MapFunction arc = MapFunction::create({{source, targetPath}});
    // Relocations that affect namespace at and below the target site apply across the arc.
    if (target.layerStack->hasRelocates()) return target.layerStack->relocatesAt(targetPath).compose(arc);
    return arc;
}

void inertSubtree(Graph& g, int n) {
    g.nodes[n].inert = true;
    for (int c : g.nodes[n].children) inertSubtree(g, c);
}

bool hasClassBasedChild(const Graph& g, int n) {
    for (int c : g.nodes[n].children)
        if (isClassBased(g.nodes[c].arc)) return true;
    return false;
}

bool hasSpecializesChild(const Graph& g, int n) {
    for (int c : g.nodes[n].children)
        if (g.nodes[c].arc == ArcType::Specialize) return true;
    return false;
}

bool isPropagatedSpecializesNode(const Graph& g, int n) {
    const Node& node = g.nodes[n];
    if (node.arc != ArcType::Specialize || node.parent != 0 || node.origin < 0) return false;
    const Node& o = g.nodes[node.origin];
    return node.layerStack == o.layerStack && node.path == o.path;
}

int classHierarchyInstance(const Graph& g, int n, int* classNode) {
    NodeRef start{const_cast<Graph*>(&g), n};
    const int depth = start.depthBelowIntroduction();
    NodeRef instance = start, cls;
    while (isClassBased(instance.arc()) && instance.depthBelowIntroduction() == depth) {
        cls = instance;
        instance = instance.parent();
    }
    if (classNode) *classNode = cls.index;
    return instance.index;
}

// ---- tasks -------------------------------------------------------------------------------

bool Indexer::lessPriority(const Task& a, const Task& b) {
    if (a.type != b.type) return a.type > b.type;
    switch (a.type) {
        case Task::EvalNodePayload:
            return compareNodeStrength(out.graph, a.node, b.node) == 1;
        case Task::EvalNodeVariantAuthored:
        case Task::EvalNodeVariantFallback:
            if (a.node != b.node) return compareNodeStrength(out.graph, a.node, b.node) == 1;
            return a.vsetNum > b.vsetNum;
        case Task::EvalNodeVariantNoneFound:
            if (a.node != b.node) return a.node > b.node;
            return a.vsetNum > b.vsetNum;
        case Task::EvalImpliedClasses:
            return b.node > a.node;  // descendants (added later) before their ancestors
        default:
            return a.node > b.node;
    }
}

void Indexer::addTask(Task task) {
    if (task.type == Task::EvalImpliedClasses || task.type == Task::EvalImpliedSpecializes)
        if (!impliedTasks.insert({task.type, task.node}).second) return;
    tasks.push_back(std::move(task));
    std::push_heap(tasks.begin(), tasks.end(), [this](const Task& a, const Task& b) { return lessPriority(a, b); });
}

Task Indexer::popTask() {
    if (tasks.empty()) return {};
    std::pop_heap(tasks.begin(), tasks.end(), [this](const Task& a, const Task& b) { return lessPriority(a, b); });
    Task t = std::move(tasks.back());
    tasks.pop_back();
    if (t.type == Task::EvalImpliedClasses || t.type == Task::EvalImpliedSpecializes)
        impliedTasks.erase({t.type, t.node});
    return t;
}

void Indexer::retryVariantTasks() {
    // Variant sets that found no selection, or fell back, may find one among new opinions.
    for (auto i = tasks.begin(); i != tasks.end(); ++i)
        if (i->type == Task::EvalNodeVariantFallback || i->type == Task::EvalNodeVariantNoneFound) {
            i->type = Task::EvalNodeVariantAuthored;
            std::push_heap(tasks.begin(), i + 1, [this](const Task& a, const Task& b) { return lessPriority(a, b); });
        }
}

void Indexer::addTasksRecursively(int n, bool skipExpressed, bool skipCompleted, bool unresolvedErrors) {
    for (int c : std::vector<int>(out.graph.nodes[n].children))
        addTasksRecursively(c, skipExpressed, skipCompleted, unresolvedErrors);
    NodeRef node = ref(n);
    const bool contributes = node.node().hasSpecs && node.canContributeSpecs();
    const int mask = contributes ? scanArcs(node.node()) : 0;
    if (unresolvedErrors && (node.arc() == ArcType::Reference || node.arc() == ArcType::Payload))
        addTask({Task::EvalUnresolvedPrimPathError, n});
    if (evaluateVariants && (mask & kVariants)) addTask({Task::EvalNodeVariantSets, n});
    if (skipCompleted) return;
    if (!skipExpressed) {
        if (mask & kSpecializes) addTask({Task::EvalNodeSpecializes, n});
        if (mask & kInherits) addTask({Task::EvalNodeInherits, n});
        if (mask & kPayloads) addTask({Task::EvalNodePayload, n});
        if (mask & kReferences) addTask({Task::EvalNodeReferences, n});
        if (node.layerStack()->hasRelocates()) addTask({Task::EvalNodeRelocations, n});
    }
    if (node.arc() == ArcType::Relocate) addTask({Task::EvalImpliedRelocations, n});
}

void Indexer::addTasksForNode(int n, bool skipExpressed, bool skipCompleted) {
    if (!skipCompleted) {
        if (isClassBased(out.graph.nodes[n].arc)) {
            addTask({Task::EvalImpliedClasses, findStartingNodeForImpliedClasses(n)});
        } else if (hasClassBasedChild(out.graph, n)) {
            addTask({Task::EvalImpliedClasses, n});
        }
        if (evaluateImpliedSpecializes) {
            if (int base = findStartingNodeForImpliedSpecializes(n); base >= 0)
                addTask({Task::EvalImpliedSpecializes, base});
            else if (hasSpecializesChild(out.graph, n))
                addTask({Task::EvalImpliedSpecializes, n});
        }
    }
    addTasksRecursively(n, skipExpressed, skipCompleted, /*unresolvedErrors=*/previousFrame == nullptr);
}

void Indexer::run() {
    for (;;) {
        Task t = popTask();
        switch (t.type) {
            case Task::EvalNodeRelocations:
                evalRelocations(t.node);
                break;
            case Task::EvalImpliedRelocations:
                evalImpliedRelocations(t.node);
                break;
            case Task::EvalNodeReferences:
                evalReferences(t.node, false);
                break;
            case Task::EvalNodePayload:
                evalReferences(t.node, true);
                break;
            case Task::EvalNodeInherits:
                evalClassArcs(t.node, ArcType::Inherit);
                break;
            case Task::EvalImpliedClasses:
                evalImpliedClasses(t.node);
                break;
            case Task::EvalNodeSpecializes:
                evalClassArcs(t.node, ArcType::Specialize);
                break;
            case Task::EvalImpliedSpecializes:
                evalImpliedSpecializes(t.node);
                break;
            case Task::EvalNodeVariantSets:
                evalVariantSets(t.node);
                break;
            case Task::EvalNodeVariantAuthored:
                evalVariantAuthored(t.node, t.vset, t.vsetNum);
                break;
            case Task::EvalNodeVariantFallback:
                evalVariantFallback(t.node, t.vset, t.vsetNum);
                break;
            case Task::EvalNodeVariantNoneFound:
                break;  // a marker for retryVariantTasks
            case Task::EvalUnresolvedPrimPathError:
                evalUnresolvedPrimPath(t.node);
                break;
            case Task::None:
                return;
        }
    }
}

// ---- starting from the parent's index -----------------------------------------------------

namespace {
void convertNodeForChild(Graph& g, int n, bool usd, bool isRoot) {
    Node& node = g.nodes[n];
    if (node.hasSpecs) node.hasSpecs = hasPrimSpecs(*node.layerStack, node.path);
    if (!usd && !node.inert && !node.culled && node.hasSpecs && !node.privatePermission)
        node.privatePermission = isPrivate(*node.layerStack, node.path);
    for (int c : node.children) convertNodeForChild(g, c, usd, false);
    if (!isRoot) g.nodes[n].dueToAncestor = true;
}

// Pcp_ChildNodeIsInstanceable. The cheap tests first: the dependency walks up to the root, and
// in a chain of N ancestral references every node of every child's index asking it made
// composing N children cost N^3 (issue 17 item 5).
bool nodeIsInstanceable(NodeRef n) {
    return n.node().hasSpecs && n.canContributeSpecs() && n.hasTransitiveDirectDependency();
}

// `direct`: some node from `n`'s parent up to the root (the root excluded) is not due to an
// ancestor, so that n.hasTransitiveDirectDependency() is direct || !n.dueToAncestor: one walk
// down the graph instead of one up it per node.
bool hasInstanceableData(const Graph& g, int n, bool direct = false) {
    const Node& node = g.nodes[n];
    if (node.culled) return false;
    if (n != 0) {
        direct = direct || !node.dueToAncestor;
        if (direct && node.hasSpecs && NodeRef{const_cast<Graph*>(&g), n}.canContributeSpecs()) return true;
    }
    for (int c : node.children)
        if (hasInstanceableData(g, c, direct)) return true;
    return false;
}

// Pcp_PrimIndexIsInstanceable: instanceable data somewhere, and instanceable = true.
bool isInstanceable(const Graph& g, const IndexInputs& inputs) {
    if (!inputs.instancing || !hasInstanceableData(g, 0)) return false;
    for (int n : strengthOrder(g)) {
        NodeRef node{const_cast<Graph*>(&g), n};
        if (!node.canContributeSpecs()) continue;
        for (const auto& layer : node.layerStack()->layers) {
            const Spec* spec = layer->spec(node.path());
            const Value* v = spec ? spec->field("instanceable") : nullptr;
            bool b = false;
            if (v && v->asBool(b)) return b;
        }
    }
    return false;
}

// Below an instance only the nodes that instances can share may speak (the local opinions of
// the instance's own layer stack are discarded).
void disableNonInstanceable(Graph& g, int n) {
    if (g.nodes[n].culled) return;
    if (n != 0 && nodeIsInstanceable({&g, n})) return;
    g.nodes[n].inert = true;
    for (int c : g.nodes[n].children) disableNonInstanceable(g, c);
}

void appendChildName(Graph& g, const SdfPath& childPath) {
    const SdfPath parent = parentPath(childPath);
    const std::string name = childPath.name();
    for (Node& n : g.nodes) n.path = n.path == parent ? childPath : n.path.appendChild(name);
}

void buildFromAncestor(const LayerStack* stack, const SdfPath& path, const LayerStack* rootStack,
                       int ancestorRecursionDepth, StackFrame* previousFrame, bool evaluateImpliedSpecializes,
                       bool rootNodeShouldContributeSpecs, const IndexInputs& inputs, IndexOutputs& out) {
    bool ancestorInstanceable = false;
    const SdfPath parent = parentPath(path);
    const PrimIndex* cached = nullptr;
    if (!previousFrame && evaluateImpliedSpecializes && stack == inputs.context->rootLayerStack())
        cached = inputs.context->cachedIndex(parent);
    if (cached) {
        out.graph = cached->graph;
        ancestorInstanceable = cached->graph.instanceable;
    } else {
        buildPrimIndex(stack, parent, stack, parent, ancestorRecursionDepth + 1, evaluateImpliedSpecializes,
                       /*evaluateVariants=*/true, /*rootNodeShouldContributeSpecs=*/true, previousFrame, inputs, out);
        ancestorInstanceable = isInstanceable(out.graph, inputs);
    }
    if (ancestorInstanceable) disableNonInstanceable(out.graph, 0);
    appendChildName(out.graph, path);
    out.graph.hasPayloads = false;
    out.graph.instanceable = false;
    convertNodeForChild(out.graph, 0, inputs.usd, true);
    if (inputs.cull) cullSubtreesWithNoOpinions(out.graph, 0, rootStack);
    if (!rootNodeShouldContributeSpecs) out.graph.nodes[0].inert = true;
}
}  // namespace

void buildPrimIndex(const LayerStack* stack, const SdfPath& path, const LayerStack* rootStack, const SdfPath& rootPath,
                    int ancestorRecursionDepth, bool evaluateImpliedSpecializes, bool evaluateVariants,
                    bool rootNodeShouldContributeSpecs, StackFrame* previousFrame, const IndexInputs& inputs,
                    IndexOutputs& out) {
    if (path.isAbsoluteRoot() || isVariantSelectionPath(path)) {
        out.graph = Graph{};
        out.graph.usd = inputs.usd;
        Node root;
        root.layerStack = stack;
        root.path = path;
        root.hasSpecs = hasPrimSpecs(*stack, path);
        root.inert = !rootNodeShouldContributeSpecs && !path.isAbsoluteRoot();
        out.graph.nodes.push_back(std::move(root));
        if (path.isAbsoluteRoot()) return;  // no arcs live on the pseudo-root
    } else {
        buildFromAncestor(stack, path, rootStack, ancestorRecursionDepth, previousFrame, evaluateImpliedSpecializes,
                          rootNodeShouldContributeSpecs, inputs, out);
    }
    Indexer indexer{rootStack,
                    rootPath,
                    ancestorRecursionDepth,
                    inputs,
                    out,
                    previousFrame,
                    evaluateImpliedSpecializes,
                    evaluateVariants,
                    {},
                    {},
                    false};
    indexer.addTasksRecursively(0, false, false, false);
    indexer.run();
}

namespace {
// Opinions stronger than a private node's are not allowed (_EnforcePermissions).
void enforcePermissions(Graph& g, std::vector<Diagnostic>& errors) {
    std::vector<int> order = strengthOrder(g);
    int privateNode = -1;
    for (auto it = order.rbegin(); it != order.rend(); ++it) {
        NodeRef n{&g, *it};
        if (!n.canContributeSpecs()) continue;
        if (privateNode >= 0) {
            n.node().restricted = true;
            if (n.node().hasSpecs && hasPrimSpecs(*n.layerStack(), n.path())) {
                const Layer* layer = nullptr;
                for (auto l = n.layerStack()->layers.rbegin(); l != n.layerStack()->layers.rend(); ++l)
                    if ((*l)->spec(n.path())) layer = l->get();
                const Spec* spec = layer->spec(n.path());
                errors.push_back({{layer->path, spec->pos.line, spec->pos.column},
                                  fmt::format("<{}> may not override the private prim <{}> in @{}@; its opinions are "
                                              "ignored",
                                              n.path().str(), g.nodes[privateNode].path.str(),
                                              g.nodes[privateNode].layerStack->rootLayer().path)});
            }
        }
        if (privateNode < 0 && n.node().privatePermission) privateNode = *it;
    }
}
}  // namespace

PrimIndex computePrimIndex(const SdfPath& path, const IndexInputs& inputs) {
    const LayerStack* stack = inputs.context->rootLayerStack();
    IndexOutputs out;
    buildPrimIndex(stack, path, stack, path, 0, true, true, true, nullptr, inputs, out);
    if (!inputs.usd) enforcePermissions(out.graph, out.errors);
    out.graph.instanceable = isInstanceable(out.graph, inputs);
    PrimIndex index;
    index.graph = finalized(std::move(out.graph));
    index.errors = std::move(out.errors);
    for (int n = 0; n < static_cast<int>(index.graph.nodes.size()); ++n) {
        NodeRef node{&index.graph, n};
        if (node.node().culled || !node.canContributeSpecs()) continue;
        const auto& layers = node.layerStack()->layers;
        for (int i = 0; i < static_cast<int>(layers.size()); ++i)
            if (layers[i]->spec(node.path())) index.primStack.emplace_back(n, i);
    }
    return index;
}

}  // namespace heliograph::usd::pcp
