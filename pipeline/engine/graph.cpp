#include "pipeline/engine/graph.h"

#include <algorithm>
#include <stdexcept>

namespace heliograph::engine {

namespace {
constexpr const char* kKeySchema = "heliograph stage key 1";

void mergeLabels(NodeLabels& into, const NodeLabels& from) {
    for (const auto& [group, names] : from) {
        auto& mine = into[group];
        for (const auto& n : names)
            if (std::find(mine.begin(), mine.end(), n) == mine.end()) mine.push_back(n);
    }
}
}  // namespace

std::string stageKey(const Stage& stage, const std::vector<std::string>& inputKeys, std::string* text) {
    KeyBuilder k;
    k.add("schema", kKeySchema);
    k.add("stage", stage.name());
    k.add("version", stage.version());
    stage.describe(k);
    auto pins = stage.inputPins();
    for (std::size_t i = 0; i < inputKeys.size(); ++i)
        k.add("input:" + (i < pins.size() ? pins[i].name : std::to_string(i)), inputKeys[i]);
    if (text) *text = k.text();
    return k.hash();
}

NodeId Graph::add(std::shared_ptr<const Stage> stage, std::vector<std::optional<NodeId>> inputs, const NodeLabels& labels) {
    auto pins = stage->inputPins();
    if (pins.size() != inputs.size())
        throw std::logic_error(stage->name() + ": " + std::to_string(pins.size()) + " pins, " +
                               std::to_string(inputs.size()) + " inputs wired");
    std::vector<std::string> inputKeys;
    for (std::size_t i = 0; i < pins.size(); ++i) {
        if (!inputs[i]) {
            if (!pins[i].optional) throw std::logic_error(stage->name() + ": required pin " + pins[i].name + " unwired");
            inputKeys.push_back("-");
            continue;
        }
        const Node& from = nodes_.at(*inputs[i]);
        if (pins[i].artifact) {
            if (!from.stage->persistent())
                throw std::logic_error(stage->name() + ": artifact pin " + pins[i].name + " wired to " +
                                       from.stage->name() + ", which keeps no artifact");
        } else if (from.stage->outputType() != *pins[i].type) {
            throw std::logic_error(stage->name() + ": pin " + pins[i].name + " expects " + pins[i].type->name() +
                                   ", " + from.stage->name() + " produces " + from.stage->outputType().name());
        }
        inputKeys.push_back(from.outputKey);
    }
    std::string text;
    std::string key = stageKey(*stage, inputKeys, &text);
    if (auto it = byKey_.find(key); it != byKey_.end()) {
        mergeLabels(nodes_[it->second].labels, labels);
        return it->second;
    }
    NodeId id = nodes_.size();
    for (const auto& in : inputs)
        if (in) nodes_[*in].consumers.push_back(id);
    nodes_.push_back(Node{std::move(stage), std::move(inputs), key, std::move(text), key, labels, {}});
    byKey_[key] = id;
    return id;
}

void Graph::setOutputKey(NodeId id, const std::string& digest) {
    Node& n = nodes_.at(id);
    if (n.outputKey == "output:" + digest) return;  // one node shared by two scenes of the same bytes
    if (!n.consumers.empty())
        throw std::logic_error(n.stage->name() + ": its output key is set after consumers were keyed by it");
    n.outputKey = "output:" + digest;
}

std::optional<NodeId> Graph::find(const std::string& key) const {
    auto it = byKey_.find(key);
    if (it == byKey_.end()) return std::nullopt;
    return it->second;
}

}  // namespace heliograph::engine
