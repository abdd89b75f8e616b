#include "formats/usd/pcp_layer_stack.h"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "formats/usd/pcp_path.h"
#include "formats/usd/variable_expression.h"

namespace heliograph::usd::pcp {

namespace {
TextPos subLayerPos(const Layer& layer, std::size_t i) {
    return i < layer.subLayerPos.size() ? layer.subLayerPos[i] : TextPos{};
}

void overVariables(const Layer* layer, VariableMap& into) {
    const Value* v = layer ? layer->meta("expressionVariables") : nullptr;
    const Dictionary* d = v ? v->dictionary() : nullptr;
    if (!d) return;
    for (const auto& [k, value] : d->entries) into[k] = value;
}

bool truthy(const Value* v) {
    if (!v) return false;
    bool b = false;
    if (v->asBool(b)) return b;
    std::string s;
    return v->asString(s) && (s == "true" || s == "True");
}

std::string stringField(const Layer& layer, const char* key) {
    std::string s;
    if (const Value* v = layer.meta(key)) v->asString(s);
    return s;
}

struct StackBuilder {
    LayerStack& stack;
    const LayerOpener& open;
    std::string sessionOwner;
    std::set<const Layer*> seen;  // the chain being expanded: a cycle is a layer that reappears

    // The sublayers of `layer` that open, in order (Pcp's _BuildLayerStack); a missing
    // sublayer or a cycle is a diagnostic and the sublayer is skipped.
    std::vector<std::shared_ptr<const Layer>> sublayers(const Layer& layer) {
        std::vector<std::shared_ptr<const Layer>> out;
        const Value* subs = layer.meta("subLayers");
        const List* list = subs ? subs->get<List>() : nullptr;
        for (std::size_t i = 0; list && i < list->items.size(); ++i) {
            std::string authored;
            list->items[i].asString(authored);
            TextPos at = subLayerPos(layer, i);
            SourceLocation where{layer.path, at.line, at.column};
            if (isVariableExpression(authored)) {
                std::string error;
                std::string evaluated = evaluateVariableExpression(authored, stack.expressionVariables, error);
                if (!error.empty()) {
                    stack.errors.push_back({where, fmt::format("error evaluating expression {} for sublayer: {}; "
                                                               "the sublayer is ignored",
                                                               authored, error)});
                    continue;
                }
                if (evaluated.empty()) continue;  // an expression may choose no layer
                authored = evaluated;
            }
            std::string error;
            auto sub = open(authored, layer, at, error);
            if (!sub) {
                stack.errors.push_back(
                    {where, fmt::format("could not open sublayer @{}@ ({}); it is ignored", authored, error)});
                continue;
            }
            if (seen.count(sub.get())) {
                stack.errors.push_back(
                    {where, fmt::format("sublayer cycle: @{}@ includes itself; the sublayer is ignored", authored)});
                continue;
            }
            out.push_back(std::move(sub));
        }
        // A layer with owned sublayers puts the session owner's first (_ApplyOwnedSublayerOrder).
        if (!sessionOwner.empty() && truthy(layer.meta("hasOwnedSubLayers")))
            std::stable_partition(out.begin(), out.end(),
                                  [&](const auto& l) { return stringField(*l, "owner") == sessionOwner; });
        return out;
    }

    void add(const std::shared_ptr<const Layer>& layer) {
        seen.insert(layer.get());
        stack.layers.push_back(layer);
        for (const auto& sub : sublayers(*layer)) add(sub);
        seen.erase(layer.get());  // the same layer may appear twice, only not inside itself
    }
};
}  // namespace

const MapFunction& LayerStack::relocatesAt(const SdfPath& path) const {
    auto it = relocatesAtCache_.find(path);
    if (it != relocatesAtCache_.end()) return it->second;
    // _FilterRelocationsForPath: the combined relocates at and below `path`, then the
    // incremental ones whose targets are not already mapped (keeps the function invertible).
    std::vector<MapFunction::Pair> pairs;
    std::set<SdfPath> targets;
    auto gather = [&](const RelocatesMap& m) {
        for (auto i = m.lower_bound(path);
             i != m.end() && i->first.str().compare(0, path.str().size(), path.str()) == 0; ++i) {
            if (!i->first.hasPrefix(path) || targets.count(i->second)) continue;
            pairs.push_back(*i);
            targets.insert(i->second);
        }
    };
    gather(relocatesSourceToTarget);
    gather(incrementalSourceToTarget);
    pairs.emplace_back(SdfPath::absoluteRoot(), SdfPath::absoluteRoot());
    return relocatesAtCache_.emplace(path, MapFunction::create(std::move(pairs))).first->second;
}

std::unique_ptr<LayerStack> buildLayerStack(std::shared_ptr<const Layer> root, std::shared_ptr<const Layer> session,
                                            const VariableMap* overrides, const LayerOpener& open,
                                            const LayerStackOptions& options) {
    auto stack = std::make_unique<LayerStack>();
    stack->root = root;
    stack->session = session;
    // PcpExpressionVariables: the root layer's, the session layer's over them, then the
    // referencing layer stack's over both.
    overVariables(root.get(), stack->expressionVariables);
    overVariables(session.get(), stack->expressionVariables);
    if (overrides)
        for (const auto& [k, v] : *overrides) stack->expressionVariables[k] = v;
    StackBuilder builder{*stack, open, {}, {}};
    if (session) {
        builder.add(session);
        // The session owner comes from the session layer or its sublayers.
        for (const auto& l : stack->layers)
            if (builder.sessionOwner.empty()) builder.sessionOwner = stringField(*l, "sessionOwner");
    }
    builder.add(root);
    computeRelocates(*stack, options);
    return stack;
}

std::vector<std::pair<SdfPath, SdfPath>> relocatesPairs(const Value& v) {
    std::vector<std::pair<SdfPath, SdfPath>> out;
    const List* list = v.get<List>();
    if (!list) return out;
    for (const auto& item : list->items) {
        const List* pair = item.get<List>();
        if (!pair || pair->items.size() != 2) continue;
        const SdfPath* a = pair->items[0].get<SdfPath>();
        const SdfPath* b = pair->items[1].get<SdfPath>();
        if (a && b) out.emplace_back(*a, *b);
    }
    return out;
}

}  // namespace heliograph::usd::pcp
