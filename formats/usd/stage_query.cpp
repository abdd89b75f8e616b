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
std::string outsideRootMessage(const std::string& authored, const std::string& resolved, const std::string& root) {
    return fmt::format(
        "asset path @{}@ resolves to {}, outside the asset root {} (--allow-outside-root reads it anyway)", authored,
        fs::absolute(resolved).lexically_normal().string(), root);
}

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
        if (spec && (field.empty() || spec->field(field))) return {spec, op.layer, op.node};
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
namespace {
std::vector<SdfPath> composeTargets(const Stage& stage, const Prim& prim, const std::string& name,
                                    const std::string& field) {
    // Weakest first, applying each list-op, remembering the node each item was authored in.
    std::vector<std::pair<SdfPath, int>> items;
    for (auto it = prim.opinions.rbegin(); it != prim.opinions.rend(); ++it) {
        const Spec* spec = it->layer->spec(it->path.appendProperty(name));
        const Value* v = spec ? spec->field(field) : nullptr;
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
