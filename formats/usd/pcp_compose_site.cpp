#include "formats/usd/pcp_compose_site.h"

#include <list>
#include <map>

namespace heliograph::usd::pcp {

namespace {
using ItemList = std::list<SourcedItem>;
using Index = std::map<std::string, ItemList::iterator>;

struct ListOpApplier {
    const std::function<std::optional<Value>(const Value&, const Layer&)>& map;
    const std::function<std::string(const Value&)>& key;
    const Layer& layer;
    ItemList& items;
    Index& index;

    std::optional<Value> mapped(const Value& v) const { return map ? map(v, layer) : std::optional<Value>(v); }

    void insertUnique(const Value& raw) {
        auto v = mapped(raw);
        if (!v) return;
        std::string k = key(*v);
        if (index.count(k)) return;
        index[k] = items.insert(items.end(), SourcedItem{*v, &layer});
    }
    void insertOrMove(const Value& raw, bool front) {
        auto v = mapped(raw);
        if (!v) return;
        std::string k = key(*v);
        auto pos = front ? items.begin() : items.end();
        auto it = index.find(k);
        if (it == index.end()) {
            index[k] = items.insert(pos, SourcedItem{*v, &layer});
        } else {
            it->second->layer = &layer;
            if (it->second != pos) items.splice(pos, items, it->second);
        }
    }
    void remove(const Value& raw) {
        auto v = mapped(raw);
        if (!v) return;
        auto it = index.find(key(*v));
        if (it == index.end()) return;
        items.erase(it->second);
        index.erase(it);
    }
    void reorder(const ValueList& order) {
        std::vector<std::string> unique;
        std::set<std::string> orderSet;
        for (const Value& raw : order)
            if (auto v = mapped(raw); v && orderSet.insert(key(*v)).second) unique.push_back(key(*v));
        if (unique.empty()) return;
        ItemList scratch;
        scratch.splice(scratch.begin(), items);
        for (const std::string& k : unique) {
            auto it = index.find(k);
            if (it == index.end()) continue;
            auto e = std::next(it->second);
            while (e != scratch.end() && !orderSet.count(key(e->value))) ++e;
            items.splice(items.end(), scratch, it->second, e);
        }
        items.splice(items.begin(), scratch);
    }
};
}  // namespace

std::vector<SourcedItem> composeListOp(const LayerStack& stack, const SdfPath& path, const std::string& field,
                                       const std::function<std::optional<Value>(const Value&, const Layer&)>& map,
                                       const std::function<std::string(const Value&)>& key) {
    ItemList items;
    Index index;
    for (auto it = stack.layers.rbegin(); it != stack.layers.rend(); ++it) {
        const Spec* spec = (*it)->spec(path);
        const Value* v = spec ? spec->field(field) : nullptr;
        const ListOp* op = v ? v->listOp() : nullptr;
        if (!op) continue;
        ListOpApplier a{map, key, **it, items, index};
        if (op->isExplicit) {
            items.clear();
            index.clear();
            for (const Value& x : op->explicitItems) a.insertUnique(x);
            continue;
        }
        for (const Value& x : op->deleted) a.remove(x);
        for (const Value& x : op->added) a.insertUnique(x);
        for (auto r = op->prepended.rbegin(); r != op->prepended.rend(); ++r) a.insertOrMove(*r, true);
        for (const Value& x : op->appended) a.insertOrMove(x, false);
        a.reorder(op->ordered);
    }
    return {items.begin(), items.end()};
}

bool hasPrimSpecs(const LayerStack& stack, const SdfPath& path) {
    for (const auto& l : stack.layers)
        if (l->spec(path)) return true;
    return false;
}

bool isPrivate(const LayerStack& stack, const SdfPath& path) {
    for (const auto& l : stack.layers) {
        const Spec* spec = l->spec(path);
        const Value* v = spec ? spec->field("permission") : nullptr;
        std::string s;
        if (v && v->asString(s)) return s == "private";
    }
    return false;
}

std::optional<std::string> variantSelection(const LayerStack& stack, const SdfPath& path, const std::string& set,
                                            const Layer** layer) {
    for (const auto& l : stack.layers) {
        const Spec* spec = l->spec(path);
        const Value* v = spec ? spec->field("variantSelection") : nullptr;
        const Dictionary* d = v ? v->dictionary() : nullptr;
        const Value* sel = d ? d->find(set) : nullptr;
        std::string s;
        if (sel && sel->asString(s)) {
            if (layer) *layer = l.get();
            return s;
        }
    }
    return std::nullopt;
}

std::vector<std::string> variantSetNames(const LayerStack& stack, const SdfPath& path) {
    std::vector<std::string> out;
    auto key = [](const Value& v) {
        std::string s;
        v.asString(s);
        return s;
    };
    for (auto& item : composeListOp(stack, path, "variantSetNames", nullptr, key)) out.push_back(key(item.value));
    return out;
}

std::set<std::string> variantOptions(const LayerStack& stack, const SdfPath& path, const std::string& set) {
    std::set<std::string> out;
    SdfPath setPath = path.appendVariantSelection(set, "");
    for (const auto& l : stack.layers)
        if (const Spec* spec = l->spec(setPath)) out.insert(spec->variantChildren.begin(), spec->variantChildren.end());
    return out;
}

std::vector<std::pair<SdfPath, SourceLocation>> classArcs(const LayerStack& stack, const SdfPath& path,
                                                          const std::string& field) {
    auto key = [](const Value& v) {
        const SdfPath* p = v.get<SdfPath>();
        return p ? p->str() : std::string();
    };
    std::vector<std::pair<SdfPath, SourceLocation>> out;
    for (auto& item : composeListOp(stack, path, field, nullptr, key)) {
        const SdfPath* p = item.value.get<SdfPath>();
        if (!p) continue;
        const Spec* spec = item.layer->spec(path);
        auto pos = spec->fieldPos.find(field);
        TextPos at = pos != spec->fieldPos.end() ? pos->second : spec->pos;
        out.emplace_back(*p, SourceLocation{item.layer->path, at.line, at.column});
    }
    return out;
}

void applyListOrdering(std::vector<std::string>& items, const std::vector<std::string>& order) {
    if (order.empty() || items.empty()) return;
    std::list<std::string> scratch(items.begin(), items.end());
    std::map<std::string, std::list<std::string>::iterator> index;
    for (auto i = scratch.begin(); i != scratch.end(); ++i) index[*i] = i;
    std::set<std::string> orderSet;
    std::vector<std::string> unique;
    for (const auto& o : order)
        if (orderSet.insert(o).second) unique.push_back(o);
    std::list<std::string> result;
    for (const auto& o : unique) {
        auto j = index.find(o);
        if (j == index.end()) continue;
        auto e = std::next(j->second);
        while (e != scratch.end() && !orderSet.count(*e)) ++e;
        result.splice(result.end(), scratch, j->second, e);
    }
    result.splice(result.begin(), scratch);
    items.assign(result.begin(), result.end());
}

void composeChildNames(const LayerStack& stack, const SdfPath& path,
                       const std::function<const std::vector<std::string>*(const Spec&)>& childrenOf,
                       const char* orderField, std::vector<std::string>& order, std::set<std::string>& seen) {
    for (auto it = stack.layers.rbegin(); it != stack.layers.rend(); ++it) {
        const Spec* spec = (*it)->spec(path);
        if (!spec) continue;
        if (const auto* names = childrenOf(*spec))
            for (const auto& n : *names)
                if (seen.insert(n).second) order.push_back(n);
        if (orderField)
            if (const Value* v = spec->field(orderField)) applyListOrdering(order, v->asStringList());
    }
}

}  // namespace heliograph::usd::pcp
