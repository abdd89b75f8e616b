#include "tests/formats/usd/usda_writer.h"

#include <fmt/format.h>

#include <cmath>

namespace heliograph::test {

using namespace heliograph::usd;

namespace {

std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\', out += c;
        else if (c == '\n') out += "\\n";
        else if (c == '\t') out += "\\t";
        else if (static_cast<unsigned char>(c) < 0x20) out += fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
        else out += c;
    }
    return out + "\"";
}

std::string number(double d) {
    if (std::isnan(d)) return "nan";
    if (std::isinf(d)) return d < 0 ? "-inf" : "inf";
    return fmt::format("{}", d);  // shortest form that reads back to the same double
}

std::string asset(const std::string& a) {
    return a.find('@') == std::string::npos ? "@" + a + "@" : "@@@" + a + "@@@";
}

std::string reference(const Reference& r) {
    std::string s = r.assetPath.empty() ? "" : asset(r.assetPath);
    if (!r.primPath.empty()) s += "<" + r.primPath.str() + ">";
    if (r.offset != 0.0 || r.scale != 1.0) s += fmt::format(" (offset = {}; scale = {})", number(r.offset), number(r.scale));
    return s;
}

std::string value(const Value& v);

std::string numbers(const NumArray& a) {
    auto tuple = [&](std::size_t first) {
        std::string s = "(";
        for (int i = 0; i < a.width; ++i) s += (i ? ", " : "") + number(a.data[first + i]);
        return s + ")";
    };
    if (a.tuple) return tuple(0);
    std::string s = "[";
    for (std::size_t e = 0; e < a.size(); ++e) {
        if (e) s += ", ";
        s += a.width == 1 ? number(a.data[e]) : tuple(e * a.width);
    }
    return s + "]";
}

// The usda type of a dictionary entry.
std::string entryType(const Value& v) {
    if (v.get<bool>()) return "bool";
    if (v.get<std::int64_t>()) return "int64";
    if (v.get<double>()) return "double";
    if (v.get<std::string>()) return "string";
    if (v.get<Token>()) return "token";
    if (v.get<AssetPath>()) return "asset";
    if (v.dictionary()) return "dictionary";
    if (auto* a = v.numbers()) {
        std::string base = a->width == 1 ? "double" : a->width <= 4 ? fmt::format("double{}", a->width) : "matrix4d";
        return a->tuple ? base : base + "[]";
    }
    if (auto* l = v.get<List>()) {
        if (!l->items.empty() && l->items.front().get<AssetPath>()) return "asset[]";
        if (!l->items.empty() && l->items.front().get<bool>()) return "bool[]";
        return "string[]";
    }
    return "string";
}

std::string dictionary(const Dictionary& d) {
    std::string s = "{\n";
    for (const auto& [k, v] : d.entries) s += fmt::format("{} {} = {}\n", entryType(v), quoted(k), value(v));
    return s + "}";
}

std::string value(const Value& v) {
    if (v.isNone()) return "None";
    if (auto* b = v.get<bool>()) return *b ? "true" : "false";
    if (auto* i = v.get<std::int64_t>()) return std::to_string(*i);
    if (auto* d = v.get<double>()) return number(*d);
    if (auto* s = v.get<std::string>()) return quoted(*s);
    if (auto* t = v.get<Token>()) return t->str;
    if (auto* a = v.get<AssetPath>()) return asset(a->authored);
    if (auto* p = v.get<SdfPath>()) return "<" + p->str() + ">";
    if (auto* a = v.numbers()) return numbers(*a);
    if (auto* r = v.get<Reference>()) return reference(*r);
    if (auto* d = v.dictionary()) return dictionary(*d);
    if (auto* l = v.get<List>()) {
        std::string s = l->tuple ? "(" : "[";
        for (std::size_t i = 0; i < l->items.size(); ++i) s += (i ? ", " : "") + value(l->items[i]);
        return s + (l->tuple ? ")" : "]");
    }
    if (auto* t = v.timeSamples()) {
        std::string s = "{\n";
        for (const auto& sample : t->samples) s += fmt::format("{}: {},\n", number(sample.time), value(sample.value));
        return s + "}";
    }
    return "None";
}

std::string list(const ValueList& items) {
    std::string s = "[";
    for (std::size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + value(items[i]);
    return s + "]";
}

// One line per list-op part: "prepend key = [...]", or "key = [...]" for an explicit list.
std::vector<std::string> listOpLines(const std::string& key, const ListOp& op) {
    std::vector<std::string> lines;
    if (op.isExplicit) lines.push_back(fmt::format("{} = {}", key, op.explicitItems.empty() ? "None" : list(op.explicitItems)));
    auto part = [&](const char* word, const ValueList& items) {
        if (!items.empty()) lines.push_back(fmt::format("{} {} = {}", word, key, list(items)));
    };
    part("delete", op.deleted);
    part("add", op.added);
    part("prepend", op.prepended);
    part("append", op.appended);
    part("reorder", op.ordered);
    return lines;
}

struct Writer {
    const Layer& layer;
    UsdaText out;

    void line(int depth, const std::string& s) { out.text += std::string(4 * depth, ' ') + s + "\n"; }

    bool unwritable(const std::string& where, const std::string& field) {
        if (field != "relocates" && field != "layerRelocates") return false;
        out.skipped.push_back(where + " " + field);
        return true;
    }

    // `key = value` metadata lines (list ops as one line per part).
    void metadata(int depth, const std::string& where, const std::map<std::string, Value>& fields, bool prim) {
        for (const auto& [k, v] : fields) {
            if (unwritable(where, k) || k == "default" || k == "timeSamples" || k == "connectionPaths" ||
                k == "targetPaths" || k == "custom" || k == "variability" || k == "primOrder")
                continue;
            std::string key = k;
            if (prim && k == "variantSetNames") key = "variantSets";
            if (prim && k == "variantSelection") key = "variants";
            if (k == "documentation") {
                line(depth, value(v));
                continue;
            }
            if (auto* op = v.listOp()) {
                for (const auto& l : listOpLines(key, *op)) line(depth, l);
                continue;
            }
            if (auto* d = v.dictionary(); d && key == "variants") {
                std::string s = "variants = {\n";
                for (const auto& [set, sel] : d->entries) s += fmt::format("string {} = {}\n", set, value(sel));
                line(depth, s + "}");
                continue;
            }
            line(depth, fmt::format("{} = {}", key, value(v)));
        }
    }

    void property(int depth, const SdfPath& prim, const std::string& name) {
        const SdfPath path = prim.appendProperty(name);
        const Spec* s = layer.spec(path);
        if (!s) return;
        std::string prefix;
        if (const Value* c = s->field("custom"); c && c->get<bool>() && *c->get<bool>()) prefix += "custom ";
        if (const Value* var = s->field("variability")) {
            std::string word;
            var->asString(word);
            prefix += word + " ";
        }
        std::string meta;
        std::map<std::string, Value> rest = s->fields;
        Writer sub{layer, {}};
        sub.metadata(depth + 1, "<" + path.str() + ">", rest, false);
        out.skipped.insert(out.skipped.end(), sub.out.skipped.begin(), sub.out.skipped.end());
        const std::string metaBlock = sub.out.text.empty() ? "" : " (\n" + sub.out.text + std::string(4 * depth, ' ') + ")";
        if (s->specType == SpecType::Relationship) {
            const Value* targets = s->field("targetPaths");
            const ListOp* op = targets ? targets->listOp() : nullptr;
            if (!op) return line(depth, prefix + "rel " + name + metaBlock);
            for (const auto& l : listOpLines(name, *op)) {
                const bool keyword = l.rfind(name, 0) != 0;
                const std::string word = keyword ? l.substr(0, l.find(' ') + 1) : "";
                line(depth, word + prefix + "rel " + (keyword ? l.substr(word.size()) : l) + metaBlock);
            }
            return;
        }
        if (s->typeName.empty()) return;
        const std::string decl = prefix + s->typeName + " " + name;
        const Value* def = s->field("default");
        line(depth, decl + (def ? " = " + value(*def) : "") + metaBlock);
        if (const Value* ts = s->field("timeSamples")) line(depth, decl + ".timeSamples = " + value(*ts));
        if (const Value* c = s->field("connectionPaths"); c && c->listOp()) {
            for (const auto& l : listOpLines(name + ".connect", *c->listOp())) {
                const bool keyword = l.rfind(name, 0) != 0;
                const std::string word = keyword ? l.substr(0, l.find(' ') + 1) : "";
                line(depth, word + prefix + s->typeName + " " + (keyword ? l.substr(word.size()) : l));
            }
        }
    }

    void body(int depth, const SdfPath& path, const Spec& s) {
        if (const Value* order = s.field("primOrder")) line(depth, "reorder nameChildren = " + value(*order));
        for (const auto& p : s.properties) property(depth, path, p);
        for (const auto& c : s.primChildren) prim(depth, path.appendChild(c), c);
        for (const auto& set : s.variantSetChildren) {
            line(depth, "variantSet " + quoted(set) + " = {");
            const Spec* setSpec = layer.spec(path.appendVariantSelection(set, ""));
            for (const auto& v : setSpec ? setSpec->variantChildren : std::vector<std::string>{}) {
                const SdfPath vpath = path.appendVariantSelection(set, v);
                const Spec* vs = layer.spec(vpath);
                if (!vs) continue;
                line(depth + 1, quoted(v) + " (");
                metadata(depth + 2, "<" + vpath.str() + ">", vs->fields, true);
                line(depth + 1, ") {");
                body(depth + 2, vpath, *vs);
                line(depth + 1, "}");
            }
            line(depth, "}");
        }
    }

    void prim(int depth, const SdfPath& path, const std::string& name) {
        const Spec* s = layer.spec(path);
        if (!s || s->specType != SpecType::Prim) return;
        const char* spec = s->specifier == Specifier::Def ? "def" : s->specifier == Specifier::Class ? "class" : "over";
        line(depth, fmt::format("{} {}{} (", spec, s->typeName.empty() ? "" : s->typeName + " ", quoted(name)));
        metadata(depth + 1, "<" + path.str() + ">", s->fields, true);
        line(depth, ") {");
        body(depth + 1, path, *s);
        line(depth, "}");
    }
};

}  // namespace

UsdaText writeUsda(const Layer& layer) {
    Writer w{layer, {}};
    w.out.text = "#usda 1.0\n(\n";
    for (const auto& [k, v] : layer.metadata) {
        if (w.unwritable("layer", k)) continue;
        if (k == "doc") w.line(1, value(v));
        else if (k == "subLayers") w.line(1, "subLayers = " + value(v));
        else if (auto* op = v.listOp()) for (const auto& l : listOpLines(k, *op)) w.line(1, l);
        else w.line(1, k + " = " + value(v));
    }
    w.out.text += ")\n";
    if (const Spec* root = layer.spec(SdfPath::absoluteRoot()))
        for (const auto& c : root->primChildren) w.prim(0, SdfPath::absoluteRoot().appendChild(c), c);
    return w.out;
}

}  // namespace heliograph::test
