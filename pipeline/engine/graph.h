// The stage graph: nodes are stage instances, edges are pins. Adding a node computes its key
// from its stage's description and its inputs' keys, so keys are known before anything runs; a
// node whose key is already in the graph is the same node (one environment used by many scenes
// is baked once per run). The graph knows no workflow: what a planner left out, and why, is the
// planner's to report.
#pragma once

#include "pipeline/engine/stage.h"

#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace heliograph::engine {

using NodeId = std::size_t;

// Who a node works for, for reports and progress: named groups of names, the group a singular
// noun ({"scene": {"a", "b"}} reads "scenes": [...] in a report). The engine gives them no
// meaning; a node added twice (same key) merges the labels of both.
using NodeLabels = std::map<std::string, std::vector<std::string>>;

struct Node {
    std::shared_ptr<const Stage> stage;
    std::vector<std::optional<NodeId>> inputs;  // one per input pin; nullopt = unwired optional
    std::string key;
    std::string keyText;  // what the key hashes, for plan --json
    // What consumers' keys read for this node: its key, or (setOutputKey) a digest of what it
    // produced, so that an input change that leaves the output as it was changes nothing below.
    std::string outputKey;
    NodeLabels labels;
    std::vector<NodeId> consumers;
};

class Graph {
public:
    // Throws std::logic_error when the inputs do not match the stage's pins (count, types,
    // a required pin left unwired).
    NodeId add(std::shared_ptr<const Stage> stage, std::vector<std::optional<NodeId>> inputs,
               const NodeLabels& labels = {});

    // Keys this node's consumers by `digest` (the content of its output, known after it ran,
    // e.g. from its summary) instead of its key. Throws std::logic_error once it has consumers.
    void setOutputKey(NodeId id, const std::string& digest);

    std::size_t size() const { return nodes_.size(); }
    const Node& node(NodeId id) const { return nodes_.at(id); }
    const std::vector<Node>& nodes() const { return nodes_; }
    std::optional<NodeId> find(const std::string& key) const;

private:
    std::vector<Node> nodes_;
    std::map<std::string, NodeId> byKey_;
};

// The key of a stage with the given input keys ("-" for an unwired pin).
std::string stageKey(const Stage& stage, const std::vector<std::string>& inputKeys, std::string* text = nullptr);

}  // namespace heliograph::engine
