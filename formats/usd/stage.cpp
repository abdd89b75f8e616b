#include "formats/usd/stage.h"

#include "formats/usd/crate.h"
#include "formats/usd/mtlx_layer.h"
#include "formats/usd/parser.h"
#include "pipeline/core/error.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <set>

namespace fs = std::filesystem;

namespace heliograph::usd {

namespace {
constexpr int kMaxPrimDepth = 512;
constexpr std::size_t kMaxNodesPerPrim = 4096;

bool endsWith(const std::string& s, std::string_view suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}
std::string outsideRootMessage(const std::string& authored, const std::string& resolved, const std::string& root) {
    return fmt::format("asset path @{}@ resolves to {}, outside the asset root {} (--allow-outside-root reads it anyway)",
                       authored, fs::absolute(resolved).lexically_normal().string(), root);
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

std::shared_ptr<Layer> readLayer(const std::string& resolved, AssetResolver& resolver) {
    std::string id = resolved;
    std::string pkg, member;
    if (!splitPackagePath(id, pkg, member) && endsWith(lower(id), ".usdz")) {
        auto package = resolver.package(id);
        id = id + "[" + package->members().front().name + "]";
    }
    auto bytes = resolver.bytes(id);
    if (!bytes) throw InputError(id, "cannot read layer");
    // Crate or text by the first bytes, never by the extension (OpenUSD's .usd format sniffs the
    // same way; a package member too).
    if (isCrate(bytes->data)) return readCrate(std::move(*bytes), id);
    if (isMtlxIdentifier(id)) return readMtlxLayer(bytes->data, id);
    return parseUsda(bytes->data, id);
}

struct Stage::Impl {
    Stage& s;

    std::shared_ptr<const Layer> loadLayer(const std::string& authored, const Layer* anchor, TextPos at) {
        std::string resolved = anchor ? s.resolver_.resolve(authored, anchor->path) : authored;
        if (anchor && !s.resolver_.withinRoot(resolved))
            throw InputError(SourceLocation{anchor->path, at.line, at.column},
                             outsideRootMessage(authored, resolved, s.resolver_.root()));
        auto it = s.layers_.find(resolved);
        if (it != s.layers_.end()) return it->second;
        // A package member must exist in its package too, else the error would name only the
        // missing member ("cannot read layer") instead of the arc that asked for it.
        if (!s.resolver_.exists(resolved)) {
            if (!anchor) throw InputError(resolved, "cannot open layer: file not found");
            throw InputError(SourceLocation{anchor->path, at.line, at.column},
                             fmt::format("cannot open layer @{}@ (resolved to {})", authored, resolved));
        }
        auto layer = readLayer(resolved, s.resolver_);
        s.warnings_.insert(s.warnings_.end(), layer->warnings.begin(), layer->warnings.end());
        s.layers_[resolved] = layer;
        s.layers_[layer->path] = layer;
        return layer;
    }

    void appendSublayers(const std::shared_ptr<const Layer>& layer, LayerStack& stack, std::vector<std::string>& chain) {
        stack.layers.push_back(layer);
        const Value* subs = layer->meta("subLayers");
        const List* list = subs ? subs->get<List>() : nullptr;
        if (!list) return;
        chain.push_back(layer->path);
        for (std::size_t i = 0; i < list->items.size(); ++i) {
            std::string authored;
            list->items[i].asString(authored);
            TextPos at = i < layer->subLayerPos.size() ? layer->subLayerPos[i] : TextPos{};
            auto sub = loadLayer(authored, layer.get(), at);
            if (std::find(chain.begin(), chain.end(), sub->path) != chain.end())
                throw InputError(SourceLocation{layer->path, at.line, at.column},
                                 fmt::format("sublayer cycle: @{}@ includes itself", authored));
            appendSublayers(sub, stack, chain);
        }
        chain.pop_back();
    }

    const LayerStack* layerStack(const std::shared_ptr<const Layer>& root) {
        auto& slot = s.layerStacks_[root->path];
        if (!slot) {
            auto stack = std::make_unique<LayerStack>();
            std::vector<std::string> chain;
            appendSublayers(root, *stack, chain);
            slot = std::move(stack);
        }
        return slot.get();
    }

    static std::vector<int> strengthOrder(const Prim& prim) {
        std::vector<int> order;
        std::function<void(int)> visit = [&](int n) {
            order.push_back(n);
            std::vector<int> kids = prim.nodes[n].children;
            std::stable_sort(kids.begin(), kids.end(), [&](int a, int b) {
                const PrimNode& x = prim.nodes[a];
                const PrimNode& y = prim.nodes[b];
                if (x.arc != y.arc) return x.arc < y.arc;
                if (x.introDepth != y.introDepth) return x.introDepth > y.introDepth;
                return x.siblingOrder < y.siblingOrder;
            });
            for (int k : kids) visit(k);
        };
        if (!prim.nodes.empty()) visit(0);
        return order;
    }

    // Composes a list-op field over the specs at a node's site, weakest layer first. Each item
    // comes back with the layer that authored it.
    static std::vector<std::pair<Value, const Layer*>> composeListField(const PrimNode& node, const std::string& field) {
        ValueList items;
        std::vector<const Layer*> authors;
        for (auto it = node.layerStack->layers.rbegin(); it != node.layerStack->layers.rend(); ++it) {
            const Spec* spec = (*it)->spec(node.path);
            if (!spec) continue;
            const Value* v = spec->field(field);
            if (!v || !v->listOp()) continue;
            items = applyListOp(*v->listOp(), items);
        }
        std::vector<std::pair<Value, const Layer*>> out;
        for (auto& v : items) {
            const Layer* author = &node.layerStack->root();
            for (auto& layer : node.layerStack->layers) {
                const Spec* spec = layer->spec(node.path);
                const Value* f = spec ? spec->field(field) : nullptr;
                const ListOp* op = f ? f->listOp() : nullptr;
                if (!op) continue;
                auto has = [&](const ValueList& l) {
                    return std::any_of(l.begin(), l.end(), [&](const Value& x) { return valuesEqual(x, v); });
                };
                if (has(op->explicitItems) || has(op->prepended) || has(op->appended) || has(op->added)) {
                    author = layer.get();
                    break;
                }
            }
            out.emplace_back(std::move(v), author);
        }
        return out;
    }

    void checkCycle(const Prim& prim, int parentNode, const LayerStack* stack, const SdfPath& target,
                    const Layer& author, TextPos at) {
        for (int n = parentNode; n >= 0; n = prim.nodes[n].parent) {
            const PrimNode& a = prim.nodes[n];
            if (a.layerStack != stack) continue;
            SdfPath site = a.path.stripVariantSelections();
            if (site == target || site.hasPrefix(target))
                throw InputError(SourceLocation{author.path, at.line, at.column},
                                 fmt::format("composition cycle: <{}> in @{}@ reaches itself while composing <{}>",
                                             target.str(), stack->root().path, prim.path.str()));
        }
        if (prim.nodes.size() > kMaxNodesPerPrim)
            throw InputError(SourceLocation{author.path, at.line, at.column},
                             fmt::format("composition of <{}> exceeds {} arcs", prim.path.str(), kMaxNodesPerPrim));
    }

    int addNode(Prim& prim, int parent, const LayerStack* stack, SdfPath path, ArcType arc, SdfPath src,
                SdfPath dst, int depth) {
        PrimNode n;
        n.layerStack = stack;
        n.path = std::move(path);
        n.arc = arc;
        n.parent = parent;
        n.mapSource = std::move(src);
        n.mapTarget = std::move(dst);
        n.introDepth = depth;
        n.siblingOrder = static_cast<int>(prim.nodes[parent].children.size());
        prim.nodes.push_back(std::move(n));
        int idx = static_cast<int>(prim.nodes.size()) - 1;
        prim.nodes[parent].children.push_back(idx);
        return idx;
    }

    bool stackHasPrim(const LayerStack* stack, const SdfPath& path) {
        for (auto& l : stack->layers)
            if (l->spec(path)) return true;
        return false;
    }

    // Adds inherits, references, payloads and specializes authored at node `ni`'s site.
    void expandArcs(Prim& prim, int ni, std::vector<int>& work) {
        prim.nodes[ni].arcsDone = true;
        const PrimNode node = prim.nodes[ni];
        int depth = prim.path.depth();
        SdfPath site = node.path.stripVariantSelections();
        bool anySpec = false;
        for (auto& l : node.layerStack->layers)
            if (l->spec(node.path)) { anySpec = true; break; }
        if (!anySpec) return;

        auto addClassArcs = [&](const std::string& field, ArcType arc) {
            for (auto& [v, author] : composeListField(node, field)) {
                const SdfPath* target = v.get<SdfPath>();
                if (!target || target->empty()) continue;
                const Spec* spec = author->spec(node.path);
                TextPos at = spec && spec->fieldPos.count(field) ? spec->fieldPos.at(field) : TextPos{};
                checkCycle(prim, ni, node.layerStack, *target, *author, at);
                int k = addNode(prim, ni, node.layerStack, *target, arc, *target, site, depth);
                work.push_back(k);
            }
        };
        addClassArcs("inherits", ArcType::Inherit);

        auto addReferenceArcs = [&](const std::string& field, ArcType arc) {
            for (auto& [v, author] : composeListField(node, field)) {
                const Reference* r = v.get<Reference>();
                if (!r) continue;
                TextPos at{r->line, r->column};
                const LayerStack* stack = node.layerStack;
                if (!r->assetPath.empty()) {
                    auto layer = loadLayer(r->assetPath, author, at);
                    stack = layerStack(layer);
                }
                SdfPath target = r->primPath;
                if (target.empty()) {
                    std::string dp = stack->root().defaultPrim();
                    if (dp.empty()) {
                        s.warnings_.push_back(formatDiagnostic(
                            SourceLocation{author->path, at.line, at.column},
                            fmt::format("@{}@ has no defaultPrim; the {} of <{}> is ignored", r->assetPath,
                                        field == "payload" ? "payload" : "reference", prim.path.str())));
                        continue;
                    }
                    target = SdfPath("/" + dp);
                }
                if (!stackHasPrim(stack, target)) {
                    s.warnings_.push_back(formatDiagnostic(
                        SourceLocation{author->path, at.line, at.column},
                        fmt::format("unresolved {}: <{}> is not in @{}@", field == "payload" ? "payload" : "reference",
                                    target.str(), stack->root().path)));
                    continue;
                }
                checkCycle(prim, ni, stack, target, *author, at);
                int k = addNode(prim, ni, stack, target, arc, target, site, depth);
                work.push_back(k);
            }
        };
        addReferenceArcs("references", ArcType::Reference);
        addReferenceArcs("payload", ArcType::Payload);
        addClassArcs("specializes", ArcType::Specialize);
    }

    void drain(Prim& prim, std::vector<int>& work) {
        while (!work.empty()) {
            int n = work.back();
            work.pop_back();
            if (!prim.nodes[n].arcsDone) expandArcs(prim, n, work);
        }
    }

    std::string findSelection(const Prim& prim, const std::string& set) {
        auto o = s.options_.variantSelections.find(set);
        if (o != s.options_.variantSelections.end()) return o->second;
        for (int n : strengthOrder(prim)) {
            const PrimNode& node = prim.nodes[n];
            for (auto& l : node.layerStack->layers) {
                const Spec* spec = l->spec(node.path);
                const Value* sel = spec ? spec->field("variantSelection") : nullptr;
                const Dictionary* d = sel ? sel->dictionary() : nullptr;
                const Value* v = d ? d->find(set) : nullptr;
                std::string str;
                if (v && v->asString(str)) return str;
            }
        }
        return {};
    }

    void expandVariants(Prim& prim) {
        for (;;) {
            int next = -1;
            for (int n : strengthOrder(prim))
                if (!prim.nodes[n].variantsDone) { next = n; break; }
            if (next < 0) return;
            prim.nodes[next].variantsDone = true;
            const PrimNode node = prim.nodes[next];
            std::vector<std::string> sets;
            for (auto& [v, author] : composeListField(node, "variantSetNames"))
                for (auto& name : v.asStringList()) sets.push_back(name);
            for (auto& l : node.layerStack->layers)
                if (const Spec* spec = l->spec(node.path))
                    for (auto& name : spec->variantSetChildren)
                        if (std::find(sets.begin(), sets.end(), name) == sets.end()) sets.push_back(name);
            std::vector<int> work;
            for (auto& set : sets) {
                std::string sel = findSelection(prim, set);
                if (sel.empty()) continue;
                SdfPath vpath = node.path.appendVariantSelection(set, sel);
                int k = addNode(prim, next, node.layerStack, vpath, ArcType::Variant, {}, {}, prim.path.depth());
                work.push_back(k);
            }
            drain(prim, work);
        }
    }

    void finishPrim(Prim& prim) {
        prim.strengthOrder = strengthOrder(prim);
        for (int n : prim.strengthOrder) {
            const PrimNode& node = prim.nodes[n];
            for (auto& l : node.layerStack->layers)
                if (const Spec* spec = l->spec(node.path)) prim.opinions.push_back({l.get(), spec, node.path, n});
        }
        bool defSeen = false;
        for (auto& op : prim.opinions) {
            if (prim.typeName.empty() && !op.spec->typeName.empty() && op.spec->specType == SpecType::Prim)
                prim.typeName = op.spec->typeName;
            if (!defSeen && op.spec->specType == SpecType::Prim && op.spec->specifier != Specifier::Over) {
                prim.specifier = op.spec->specifier;
                defSeen = true;
            }
        }
        std::set<std::string> seen;
        for (auto it = prim.opinions.rbegin(); it != prim.opinions.rend(); ++it)
            for (auto& p : it->spec->properties)
                if (seen.insert(p).second) prim.propertyNames.push_back(p);
    }

    std::vector<std::string> childNames(const Prim& prim) {
        std::vector<std::string> names;
        std::set<std::string> seen;
        for (auto it = prim.opinions.rbegin(); it != prim.opinions.rend(); ++it)
            for (auto& c : it->spec->primChildren)
                if (seen.insert(c).second) names.push_back(c);
        // reorder nameChildren from the strongest opinion that has one.
        for (auto& op : prim.opinions) {
            const Value* order = op.spec->field("primOrder");
            if (!order) continue;
            std::vector<std::string> ordered;
            for (auto& n : order->asStringList())
                if (seen.count(n) && std::find(ordered.begin(), ordered.end(), n) == ordered.end()) ordered.push_back(n);
            for (auto& n : names)
                if (std::find(ordered.begin(), ordered.end(), n) == ordered.end()) ordered.push_back(n);
            names = std::move(ordered);
            break;
        }
        return names;
    }

    void composeChildren(int parentIdx) {
        std::vector<std::string> names = childNames(s.prims_[parentIdx]);
        for (auto& name : names) {
            int idx = static_cast<int>(s.prims_.size());
            s.prims_.emplace_back();
            Prim& prim = s.prims_.back();
            const Prim& parent = s.prims_[parentIdx];
            prim.name = name;
            prim.path = parent.path.appendChild(name);
            prim.parent = parentIdx;
            if (prim.path.depth() > kMaxPrimDepth)
                throw InputError(s.rootLayer_->path,
                                 fmt::format("prim namespace deeper than {} levels at <{}>", kMaxPrimDepth, prim.path.str()));
            prim.nodes = parent.nodes;
            for (auto& n : prim.nodes) {
                n.path = n.path.appendChild(name);
                n.arcsDone = false;
                n.variantsDone = false;
            }
            std::vector<int> work;
            for (int i = static_cast<int>(prim.nodes.size()) - 1; i >= 0; --i) work.push_back(i);
            drain(prim, work);
            expandVariants(prim);
            finishPrim(prim);
            // Prune nodes contributing nothing would save memory; indices stay stable instead.
            prim.abstract = parent.abstract || prim.specifier == Specifier::Class;
            s.index_[prim.path] = idx;
            s.prims_[parentIdx].children.push_back(idx);
            composeChildren(idx);
        }
    }
};

std::unique_ptr<Stage> Stage::open(const std::string& rootPath, const StageOptions& options) {
    auto stage = std::unique_ptr<Stage>(new Stage());
    stage->options_ = options;
    Impl impl{*stage};
    std::string path = fs::path(rootPath).lexically_normal().string();
    stage->resolver_.setRoot(options.assetRoot.empty() ? fs::absolute(path).parent_path().string() : options.assetRoot,
                             options.allowOutsideRoot);
    std::error_code ec;
    if (!fs::exists(path, ec)) throw InputError(path, "cannot open layer: file not found");
    stage->rootLayer_ = impl.loadLayer(path, nullptr, {});
    const LayerStack* rootStack = impl.layerStack(stage->rootLayer_);
    std::string up;
    if (const Value* v = stage->rootLayer_->meta("upAxis"); v && v->asString(up)) {
        if (up == "Y" || up == "Z") stage->upAxis_ = up;
        else stage->warnings_.push_back(fmt::format("{}: upAxis \"{}\" is not Y or Z; using Y", path, up));
    }
    double mpu;
    if (const Value* v = stage->rootLayer_->meta("metersPerUnit"); v && v->asDouble(mpu) && mpu > 0)
        stage->metersPerUnit_ = mpu;

    Prim root;
    root.path = SdfPath::absoluteRoot();
    root.specifier = Specifier::Def;
    PrimNode node;
    node.layerStack = rootStack;
    node.path = SdfPath::absoluteRoot();
    node.arcsDone = node.variantsDone = true;
    root.nodes.push_back(node);
    stage->prims_.push_back(std::move(root));
    impl.finishPrim(stage->prims_.front());
    stage->index_[SdfPath::absoluteRoot()] = 0;
    impl.composeChildren(0);
    return stage;
}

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
    SdfPath p = path.stripVariantSelections();
    for (int n = node; n >= 0 && prim.nodes[n].parent >= 0; n = prim.nodes[n].parent) {
        const PrimNode& pn = prim.nodes[n];
        if (pn.mapSource.empty()) continue;
        if (p.hasPrefix(pn.mapSource)) p = p.replacePrefix(pn.mapSource, pn.mapTarget);
    }
    return p;
}

namespace {
std::vector<SdfPath> composeTargets(const Stage& stage, const Prim& prim, const std::string& name, const std::string& field) {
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
        if (op->isExplicit) { items = translated(op->explicitItems); continue; }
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
    for (auto& e : items) out.push_back(e.first);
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
