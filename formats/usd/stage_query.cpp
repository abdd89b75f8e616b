// Reading composed values off a Stage: prim metadata, properties through the prim stack,
// relationship targets and connections translated into stage namespace, asset paths.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "formats/usd/pcp_prim_index.h"
#include "formats/usd/stage.h"
#include "pipeline/core/error.h"

namespace fs = std::filesystem;

namespace heliograph::usd {

namespace {
// Where `value` (a field of some spec in `layer`) was authored; no line when it is not found
// (a time sample, say).
SourceLocation fieldLocation(const Layer& layer, const Value& value) {
    for (const auto& [path, spec] : layer.specs)
        for (const auto& [name, v] : spec.fields)
            if (&v == &value) {
                auto pos = spec.fieldPos.find(name);
                TextPos at = pos != spec.fieldPos.end() ? pos->second : spec.pos;
                return {layer.path, at.line, at.column};
            }
    return {layer.path, 0, 0};
}
}  // namespace

const Prim* Stage::find(const SdfPath& path) const {
    auto it = index_.find(path);
    return it == index_.end() ? nullptr : &prims_[it->second];
}

const Value* Stage::primField(const Prim& prim, const std::string& field) const {
    for (auto& op : prim.opinions)
        if (const Value* v = op.spec->field(field)) return v;
    return nullptr;
}

PropertyOpinion Stage::propertyOpinion(const Prim& prim, const std::string& name, const std::string& field) const {
    for (auto& op : prim.opinions) {
        const Spec* spec = op.layer->spec(op.path.appendProperty(name));
        if (spec && (field.empty() || spec->field(field))) return {spec, op.layer, op.node, op.path.appendProperty(name)};
    }
    return {};
}

bool Stage::hasProperty(const Prim& prim, const std::string& name) const {
    return static_cast<bool>(propertyOpinion(prim, name, ""));
}

const Value* Stage::attribute(const Prim& prim, const std::string& name, std::string* typeName,
                              const Layer** layer) const {
    for (auto& op : prim.opinions) {
        const Spec* spec = op.layer->spec(op.path.appendProperty(name));
        if (!spec) continue;
        if (typeName && typeName->empty()) *typeName = spec->typeName;
        const Value* def = spec->field("default");
        const Value* ts = spec->field("timeSamples");
        if (!def && !ts) continue;
        if (layer) *layer = op.layer;
        if (def) return def->isNone() ? nullptr : def;
        const TimeSamples* samples = ts->timeSamples();
        if (!samples || samples->samples.empty()) return nullptr;
        const Value& first = samples->samples.front().value;
        return first.isNone() ? nullptr : &first;
    }
    return nullptr;
}

const Value* Stage::propertyField(const Prim& prim, const std::string& name, const std::string& field) const {
    auto op = propertyOpinion(prim, name, field);
    return op ? op.spec->field(field) : nullptr;
}

SdfPath Stage::translate(const Prim& prim, int node, const SdfPath& path) const {
    if (!prim.index || node < 0 || node >= static_cast<int>(prim.index->graph.nodes.size()))
        return path.stripVariantSelections();
    const SdfPath p = path.stripVariantSelections();
    SdfPath mapped = prim.index->graph.nodes[node].mapToRoot.mapSourceToTarget(p.primPath());
    if (mapped.empty()) return mapped;
    return p.isPropertyPath() ? mapped.appendProperty(p.propertyName()) : mapped;
}
// Pcp_PropertyIndexer::GatherPropertySpecs (pxr/usd/pcp/propertyIndex.cpp). The first spec seen
// fixes the spec type and, outside USD mode, an attribute's value type; specs that disagree are
// dropped. Outside USD mode the walk is weakest to strongest and a node's private opinion bars
// the opinions of every stronger node; USD mode walks strongest first and has no permissions.
std::vector<PropertyOpinion> Stage::propertyStack(const Prim& prim, const std::string& name) const {
    std::vector<PropertyOpinion> stack;
    const Spec* first = nullptr;
    auto consistent = [&](const Spec& spec) {
        if (!first) first = &spec;
        if (spec.specType != first->specType) return false;  // PcpErrorInconsistentPropertyType
        // PcpErrorInconsistentAttributeType (a variability mismatch conforms instead).
        return options_.usdMode || spec.specType != SpecType::Attribute || spec.typeName == first->typeName;
    };
    if (options_.usdMode) {
        for (const auto& op : prim.opinions)
            if (const Spec* spec = op.layer->spec(op.path.appendProperty(name)); spec && consistent(*spec))
                stack.push_back({spec, op.layer, op.node, op.path.appendProperty(name)});
        return stack;
    }
    bool previousPublic = true, currentPublic = true;
    int prevNode = -1;
    for (auto it = prim.opinions.rbegin(); it != prim.opinions.rend(); ++it) {
        if (it->node != prevNode) previousPublic = currentPublic, prevNode = it->node;
        const Spec* spec = it->layer->spec(it->path.appendProperty(name));
        if (!spec || !consistent(*spec)) continue;
        if (!previousPublic) continue;  // PcpErrorPropertyPermissionDenied
        stack.push_back({spec, it->layer, it->node, it->path.appendProperty(name)});
        std::string permission;
        if (const Value* v = spec->field("permission"); v && v->asString(permission))
            currentPublic = permission != "private";
    }
    std::reverse(stack.begin(), stack.end());
    return stack;
}

namespace {
std::vector<SdfPath> composeTargets(const Stage& stage, const Prim& prim, const std::string& name,
                                    const std::string& field) {
    // Weakest first through the property stack (so opinions a private one bars do not count),
    // applying each list-op, remembering the node each item was authored in.
    std::vector<std::pair<SdfPath, int>> items;
    const std::vector<PropertyOpinion> stack = stage.propertyStack(prim, name);
    for (auto it = stack.rbegin(); it != stack.rend(); ++it) {
        const Value* v = it->spec->field(field);
        const ListOp* op = v ? v->listOp() : nullptr;
        if (!op) continue;
        auto translated = [&](const ValueList& list) {
            std::vector<std::pair<SdfPath, int>> out;
            for (auto& x : list)
                if (auto* p = x.get<SdfPath>()) out.emplace_back(stage.translate(prim, it->node, *p), it->node);
            return out;
        };
        auto contains = [](const std::vector<std::pair<SdfPath, int>>& l, const SdfPath& p) {
            return std::any_of(l.begin(), l.end(), [&](auto& e) { return e.first == p; });
        };
        if (op->isExplicit) {
            items = translated(op->explicitItems);
            continue;
        }
        auto del = translated(op->deleted), pre = translated(op->prepended), app = translated(op->appended),
             add = translated(op->added);
        std::vector<std::pair<SdfPath, int>> kept;
        for (auto& e : items)
            if (!contains(del, e.first) && !contains(pre, e.first) && !contains(app, e.first)) kept.push_back(e);
        for (auto& e : add)
            if (!contains(kept, e.first)) kept.push_back(e);
        std::vector<std::pair<SdfPath, int>> out = pre;
        out.insert(out.end(), kept.begin(), kept.end());
        for (auto& e : app)
            if (!contains(out, e.first)) out.push_back(e);
        items = std::move(out);
    }
    std::vector<SdfPath> out;
    for (auto& e : items)
        if (!e.first.empty()) out.push_back(e.first);  // a target outside this prim's namespace
    return out;
}
}  // namespace

std::vector<SdfPath> Stage::relationshipTargets(const Prim& prim, const std::string& name) const {
    return composeTargets(*this, prim, name, "targetPaths");
}

std::vector<SdfPath> Stage::connections(const Prim& prim, const std::string& name) const {
    return composeTargets(*this, prim, name, "connectionPaths");
}

std::string Stage::resolveAsset(const Value& v, const Layer& layer) const {
    std::string authored;
    if (!v.asString(authored) || authored.empty()) return {};
    std::string resolved = resolver_.resolve(authored, layer.path);
    if (!resolver_.withinRoot(resolved))
        throw InputError(fieldLocation(layer, v), outsideRootMessage(authored, resolved, resolver_.root()));
    return resolved;
}

}  // namespace heliograph::usd
