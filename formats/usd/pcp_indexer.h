// Internal to prim indexing: the indexer state shared by pcp_prim_index.cpp (task loop, adding
// arcs, ancestral indexes), pcp_arcs.cpp (references, payloads, relocates), pcp_classes.cpp
// (inherits, specializes, implied arcs) and pcp_variants.cpp.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "formats/usd/pcp_prim_index.h"

namespace heliograph::usd::pcp {

// Links a recursive sub-index to the node it will hang from (PcpPrimIndex_StackFrame).
struct StackFrame {
    const LayerStack* requestedStack = nullptr;
    SdfPath requestedPath;
    NodeRef parentNode;
    const Node* arcToParent = nullptr;  // arc type and map of the arc being built
    StackFrame* previous = nullptr;
    bool skipDuplicateNodes = false;
};

// Walks from a node towards the root, crossing into outer frames (PcpPrimIndex_StackFrameIterator).
struct FrameIterator {
    NodeRef node;
    StackFrame* frame;
    void next() {
        if (!node.isRoot())
            node = node.parent();
        else
            nextFrame();
    }
    void nextFrame() {
        if (frame) {
            node = frame->parentNode;
            frame = frame->previous;
        } else {
            node = {};
        }
    }
    ArcType arc() const { return node.isRoot() && frame ? frame->arcToParent->arc : node.arc(); }
};

struct Task {
    // In evaluation priority order.
    enum Type {
        EvalNodeRelocations,
        EvalImpliedRelocations,
        EvalNodeReferences,
        EvalNodePayload,
        EvalNodeInherits,
        EvalImpliedClasses,
        EvalNodeSpecializes,
        EvalImpliedSpecializes,
        EvalNodeVariantSets,
        EvalNodeVariantAuthored,
        EvalNodeVariantFallback,
        EvalNodeVariantNoneFound,
        EvalUnresolvedPrimPathError,
        None
    };
    Type type = None;
    int node = -1;
    std::string vset;  // variant tasks only
    int vsetNum = 0;

    Task() = default;
    Task(Type t, int n, std::string set = {}, int setNum = 0)
        : type(t), node(n), vset(std::move(set)), vsetNum(setNum) {}
};

struct ArcOptions {
    bool directNodeShouldContributeSpecs = true;
    bool includeAncestralOpinions = false;
    bool skipDuplicateNodes = false;
    bool skipImpliedSpecializesCompletedNodes = false;
    bool skipTasksForExpressedArcs = false;
};

struct IndexOutputs {
    Graph graph;
    std::vector<Diagnostic> errors;
};

struct Indexer {
    const LayerStack* rootStack;  // the site this (sub-)index was asked for
    SdfPath rootPath;
    int ancestorRecursionDepth = 0;
    const IndexInputs& inputs;
    IndexOutputs& out;
    StackFrame* previousFrame = nullptr;
    bool evaluateImpliedSpecializes = true;
    bool evaluateVariants = true;
    std::vector<Task> tasks;                     // a heap, highest priority at the front
    std::set<std::pair<int, int>> impliedTasks;  // (type, node) of queued implied tasks
    bool capacityReported = false;

    NodeRef ref(int i) { return {&out.graph, i}; }
    void error(SourceLocation where, std::string message) {
        out.errors.push_back({std::move(where), std::move(message)});
    }

    // pcp_prim_index.cpp
    bool lessPriority(const Task& a, const Task& b);
    void addTask(Task task);
    Task popTask();
    void addTasksForNode(int node, bool skipExpressedArcs, bool skipCompletedForImpliedSpecializes);
    void addTasksRecursively(int node, bool skipExpressedArcs, bool skipCompletedForImpliedSpecializes,
                             bool unresolvedErrors);
    void retryVariantTasks();
    void run();
    int addArc(ArcType arc, int parent, int origin, const LayerStack* stack, const SdfPath& path, MapFunction map,
               int siblingNum, int namespaceDepth, ArcOptions opts, SourceLocation authored = {});
    int addArc(ArcType arc, int parent, int origin, const LayerStack* stack, const SdfPath& path, MapFunction map,
               int siblingNum, ArcOptions opts, SourceLocation authored = {});

    // pcp_arcs.cpp
    void evalReferences(int node, bool payloads);
    void evalUnresolvedPrimPath(int node);
    void evalRelocations(int node);
    void evalImpliedRelocations(int node);
    void elideSubtree(int node);
    void elideRelocatedSubtrees(int node);

    // pcp_classes.cpp
    void evalClassArcs(int node, ArcType arc);
    int addClassBasedArc(ArcType arc, int parent, int origin, const MapFunction& map, int siblingNum,
                         const Node* ignoreIfSameAs, SourceLocation authored);
    void evalImpliedClasses(int node);
    void evalImpliedClassTree(int dest, int src, const MapFunction& transfer, bool srcIsStartOfTree);
    void evalImpliedSpecializes(int node);
    int findStartingNodeForImpliedClasses(int node);
    int findStartingNodeForImpliedSpecializes(int node);

    // pcp_variants.cpp
    void evalVariantSets(int node);
    void evalVariantAuthored(int node, const std::string& vset, int vsetNum);
    void evalVariantFallback(int node, const std::string& vset, int vsetNum);
};

// Helpers shared by the parts.
MapFunction mapExpressionForArc(const SdfPath& source, const Node& target);
void inertSubtree(Graph& graph, int node);
bool hasClassBasedChild(const Graph& graph, int node);
bool hasSpecializesChild(const Graph& graph, int node);
bool isPropagatedSpecializesNode(const Graph& graph, int node);
int classHierarchyInstance(const Graph& graph, int node, int* classNode = nullptr);
void cullSubtreesWithNoOpinions(Graph& graph, int node, const LayerStack* rootStack);
// Builds the index of `path` in `stack` into `out` (Pcp_BuildPrimIndex).
void buildPrimIndex(const LayerStack* stack, const SdfPath& path, const LayerStack* rootStack, const SdfPath& rootPath,
                    int ancestorRecursionDepth, bool evaluateImpliedSpecializes, bool evaluateVariants,
                    bool rootNodeShouldContributeSpecs, StackFrame* previousFrame, const IndexInputs& inputs,
                    IndexOutputs& out);

}  // namespace heliograph::usd::pcp
