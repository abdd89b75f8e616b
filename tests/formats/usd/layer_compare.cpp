#include "tests/formats/usd/layer_compare.h"

#include <fmt/format.h>

#include <set>

namespace heliograph::test {
using namespace heliograph::usd;

namespace {

std::string describe(const Value& v) {
    if (v.isNone()) return "None";
    if (auto* n = v.numbers()) return fmt::format("{} numbers of width {}{}", n->data.size(), n->width, n->tuple ? " (tuple)" : "");
    std::string s;
    if (v.asString(s)) return v.typeLabel() + " '" + s + "'";
    double d;
    if (v.asDouble(d)) return fmt::format("{} {}", v.typeLabel(), d);
    return v.typeLabel();
}

// Equal, or equal once rounded to float: usda holds the decimal form of a crate's floats.
bool sameNumber(double a, double b) {
    return a == b || (a != a && b != b) || static_cast<float>(a) == static_cast<float>(b);
}

bool isEmptyArray(const Value& v) {
    if (auto* l = v.get<List>()) return !l->tuple && l->items.empty();
    if (auto* n = v.numbers()) return !n->tuple && n->data.empty();
    return false;
}

bool same(const Value& a, const Value& b);

bool sameList(const ValueList& a, const ValueList& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (!same(a[i], b[i])) return false;
    return true;
}

// The usda parser keeps an explicit list op of a key it does not know as one (`apiSchemas = [..]`)
// as the plain list; crate stores the list op. The same opinion.
const ValueList* explicitItems(const Value& v) {
    if (auto* op = v.listOp(); op && op->isExplicit && op->prepended.empty() && op->appended.empty() &&
                               op->deleted.empty() && op->added.empty() && op->ordered.empty())
        return &op->explicitItems;
    return nullptr;
}

bool same(const Value& a, const Value& b) {
    if (isEmptyArray(a) && isEmptyArray(b)) return true;
    if (auto* l = a.get<List>(); l && !l->tuple && explicitItems(b)) return sameList(l->items, *explicitItems(b));
    if (auto* l = b.get<List>(); l && !l->tuple && explicitItems(a)) return sameList(*explicitItems(a), l->items);
    double x, y;
    const bool scalarA = a.get<std::int64_t>() || a.get<double>(), scalarB = b.get<std::int64_t>() || b.get<double>();
    if (scalarA && scalarB) return a.asDouble(x) && b.asDouble(y) && sameNumber(x, y);
    if (a.resolved().v.index() != b.resolved().v.index()) return false;
    if (a.isNone()) return true;
    if (auto* p = a.get<bool>()) return *p == *b.get<bool>();
    if (auto* p = a.get<std::string>()) return *p == *b.get<std::string>();
    if (auto* p = a.get<Token>()) return p->str == b.get<Token>()->str;
    if (auto* p = a.get<AssetPath>()) return p->authored == b.get<AssetPath>()->authored;
    if (auto* p = a.get<SdfPath>()) return *p == *b.get<SdfPath>();
    if (auto* p = a.numbers()) {
        const NumArray& q = *b.numbers();
        if (p->width != q.width || p->tuple != q.tuple || p->data.size() != q.data.size()) return false;
        for (std::size_t i = 0; i < p->data.size(); ++i)
            if (!sameNumber(p->data[i], q.data[i])) return false;
        return true;
    }
    if (auto* p = a.get<List>()) return p->tuple == b.get<List>()->tuple && sameList(p->items, b.get<List>()->items);
    if (auto* p = a.get<Reference>()) {
        const Reference& q = *b.get<Reference>();
        return p->assetPath == q.assetPath && p->primPath == q.primPath && p->offset == q.offset && p->scale == q.scale;
    }
    if (auto* p = a.dictionary()) {
        const Dictionary& q = *b.dictionary();
        if (p->entries.size() != q.entries.size()) return false;
        for (auto& [k, v] : p->entries)
            if (!q.find(k) || !same(v, *q.find(k))) return false;
        return true;
    }
    if (auto* p = a.timeSamples()) {
        const TimeSamples& q = *b.timeSamples();
        if (p->samples.size() != q.samples.size()) return false;
        for (std::size_t i = 0; i < p->samples.size(); ++i)
            if (!sameNumber(p->samples[i].time, q.samples[i].time) || !same(p->samples[i].value, q.samples[i].value))
                return false;
        return true;
    }
    if (auto* p = a.listOp()) {
        const ListOp& q = *b.listOp();
        return p->isExplicit == q.isExplicit && sameList(p->explicitItems, q.explicitItems) &&
               sameList(p->prepended, q.prepended) && sameList(p->appended, q.appended) &&
               sameList(p->deleted, q.deleted) && sameList(p->added, q.added) && sameList(p->ordered, q.ordered);
    }
    return false;
}

void compareFields(const std::string& where, const std::map<std::string, Value>& a,
                   const std::map<std::string, Value>& b, std::vector<std::string>& out) {
    std::set<std::string> names;
    for (auto& [k, v] : a) names.insert(k);
    for (auto& [k, v] : b) names.insert(k);
    for (const auto& k : names) {
        auto ia = a.find(k), ib = b.find(k);
        if (ia == a.end() || ib == b.end())
            out.push_back(fmt::format("{} field '{}' only in the {} layer", where, k, ia == a.end() ? "second" : "first"));
        else if (!same(ia->second, ib->second))
            out.push_back(fmt::format("{} field '{}': {} vs {}", where, k, describe(ia->second), describe(ib->second)));
    }
}

std::size_t resolve(const Value& v) {
    std::size_t n = 1;
    if (auto* l = v.get<List>())
        for (auto& x : l->items) n += resolve(x);
    if (auto* d = v.dictionary())
        for (auto& [k, x] : d->entries) n += resolve(x);
    if (auto* t = v.timeSamples())
        for (auto& s : t->samples) n += resolve(s.value);
    if (auto* o = v.listOp())
        for (const ValueList* l : {&o->explicitItems, &o->prepended, &o->appended, &o->deleted, &o->added, &o->ordered})
            for (auto& x : *l) n += resolve(x);
    return n;
}

}  // namespace

std::vector<std::string> layerDifferences(const Layer& a, const Layer& b) {
    std::vector<std::string> out;
    compareFields("layer metadata", a.metadata, b.metadata, out);
    std::set<SdfPath> paths;
    for (auto& [p, s] : a.specs) paths.insert(p);
    for (auto& [p, s] : b.specs) paths.insert(p);
    for (const auto& p : paths) {
        const Spec* x = a.spec(p);
        const Spec* y = b.spec(p);
        const std::string where = "<" + p.str() + ">";
        if (!x || !y) {
            out.push_back(fmt::format("{} only in the {} layer", where, x ? "first" : "second"));
            continue;
        }
        if (x->specType != y->specType) out.push_back(where + " spec types differ");
        if (x->specType == SpecType::Prim && x->specifier != y->specifier) out.push_back(where + " specifiers differ");
        if (x->typeName != y->typeName) out.push_back(fmt::format("{} type '{}' vs '{}'", where, x->typeName, y->typeName));
        if (x->primChildren != y->primChildren) out.push_back(where + " primChildren differ");
        if (x->properties != y->properties) out.push_back(where + " properties differ");
        if (x->variantSetChildren != y->variantSetChildren) out.push_back(where + " variantSetChildren differ");
        if (x->variantChildren != y->variantChildren) out.push_back(where + " variantChildren differ");
        compareFields(where, x->fields, y->fields, out);
    }
    return out;
}

std::size_t resolveAllValues(const Layer& layer) {
    std::size_t n = 0;
    for (auto& [k, v] : layer.metadata) n += resolve(v);
    for (auto& [p, s] : layer.specs)
        for (auto& [k, v] : s.fields) n += resolve(v);
    return n;
}

}  // namespace heliograph::test
