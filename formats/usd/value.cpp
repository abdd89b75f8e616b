#include "formats/usd/value.h"

#include <algorithm>

namespace heliograph::usd {

namespace {
// Index of the '.' that starts the property part, skipping variant selections.
std::size_t propertyDot(const std::string& s) {
    int brace = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '{') ++brace;
        else if (s[i] == '}') --brace;
        else if (s[i] == '.' && brace == 0) {
            // "." and ".." components of relative paths are not property separators.
            bool startOfComponent = i == 0 || s[i - 1] == '/';
            if (startOfComponent) {
                while (i + 1 < s.size() && s[i + 1] == '.') ++i;
                continue;
            }
            return i;
        }
    }
    return std::string::npos;
}
}  // namespace

bool SdfPath::isPropertyPath() const { return propertyDot(text_) != std::string::npos; }

SdfPath SdfPath::appendChild(std::string_view name) const {
    if (text_ == "/") return SdfPath("/" + std::string(name));
    if (!text_.empty() && text_.back() == '}') return SdfPath(text_ + std::string(name));
    return SdfPath(text_ + "/" + std::string(name));
}

SdfPath SdfPath::appendProperty(std::string_view name) const {
    return SdfPath(text_ + "." + std::string(name));
}

SdfPath SdfPath::appendVariantSelection(std::string_view set, std::string_view sel) const {
    return SdfPath(text_ + "{" + std::string(set) + "=" + std::string(sel) + "}");
}

SdfPath SdfPath::primPath() const {
    auto dot = propertyDot(text_);
    return dot == std::string::npos ? *this : SdfPath(text_.substr(0, dot));
}

std::string SdfPath::propertyName() const {
    auto dot = propertyDot(text_);
    return dot == std::string::npos ? std::string() : text_.substr(dot + 1);
}

SdfPath SdfPath::parent() const {
    if (isPropertyPath()) return primPath();
    if (text_.size() <= 1) return SdfPath("/");
    // Strip a trailing variant selection first ("/A{v=s}" -> "/A").
    if (text_.back() == '}') {
        auto open = text_.rfind('{');
        return SdfPath(text_.substr(0, open));
    }
    auto cut = text_.find_last_of("/}");
    if (cut == std::string::npos) return SdfPath();
    if (text_[cut] == '}') return SdfPath(text_.substr(0, cut + 1));
    if (cut == 0) return SdfPath("/");
    return SdfPath(text_.substr(0, cut));
}

std::string SdfPath::name() const {
    if (isPropertyPath()) return propertyName();
    auto cut = text_.find_last_of("/}");
    return cut == std::string::npos ? text_ : text_.substr(cut + 1);
}

SdfPath SdfPath::stripVariantSelections() const {
    if (text_.find('{') == std::string::npos) return *this;
    std::string out;
    out.reserve(text_.size());
    for (std::size_t i = 0; i < text_.size(); ++i) {
        if (text_[i] == '{') {
            auto close = text_.find('}', i);
            if (close == std::string::npos) break;
            i = close;
            if (i + 1 < text_.size() && text_[i + 1] != '.' && text_[i + 1] != '{') out += '/';
            continue;
        }
        out += text_[i];
    }
    return SdfPath(out);
}

int SdfPath::depth() const {
    SdfPath p = stripVariantSelections().primPath();
    if (p.text_ == "/" || p.text_.empty()) return 0;
    return static_cast<int>(std::count(p.text_.begin(), p.text_.end(), '/'));
}

bool SdfPath::hasPrefix(const SdfPath& prefix) const {
    if (prefix.text_ == "/") return isAbsolute();
    if (text_.size() < prefix.text_.size()) return false;
    if (text_.compare(0, prefix.text_.size(), prefix.text_) != 0) return false;
    if (text_.size() == prefix.text_.size()) return true;
    char next = text_[prefix.text_.size()];
    return next == '/' || next == '.' || next == '{' || prefix.text_.back() == '}';
}

SdfPath SdfPath::replacePrefix(const SdfPath& oldPrefix, const SdfPath& newPrefix) const {
    if (!hasPrefix(oldPrefix)) return *this;
    std::string rest = oldPrefix.text_ == "/" ? text_ : text_.substr(oldPrefix.text_.size());
    if (rest == "/") rest.clear();
    if (rest.empty()) return newPrefix;
    const std::string& np = newPrefix.text_;
    if (np == "/") return SdfPath(rest[0] == '/' ? rest : "/" + rest);
    if (!np.empty() && np.back() == '}') {
        if (rest[0] == '/') rest.erase(0, 1);
        return SdfPath(np + rest);
    }
    if (rest[0] != '/' && rest[0] != '.' && rest[0] != '{') rest.insert(0, "/");
    return SdfPath(np + rest);
}

SdfPath SdfPath::makeAbsolute(const SdfPath& anchor) const {
    if (isAbsolute() || text_.empty()) return *this;
    std::string base = anchor.text_;
    std::string rel = text_;
    // A leading ".prop" names a property of the anchor.
    if (rel[0] == '.' && (rel.size() < 2 || rel[1] != '.') && (rel.size() < 2 || rel[1] != '/'))
        return SdfPath(base + rel);
    SdfPath cur = anchor;
    std::size_t i = 0;
    while (i < rel.size()) {
        if (rel.compare(i, 2, "..") == 0 && (i + 2 == rel.size() || rel[i + 2] == '/' || rel[i + 2] == '.')) {
            cur = cur.parent();
            i += 2;
            if (i < rel.size() && rel[i] == '/') ++i;
        } else if (rel.compare(i, 2, "./") == 0) {
            i += 2;
        } else {
            break;
        }
    }
    std::string rest = rel.substr(i);
    if (rest.empty()) return cur;
    if (rest[0] == '.') return SdfPath(cur.text_ + rest);
    return cur.text_ == "/" ? SdfPath("/" + rest) : SdfPath(cur.text_ + "/" + rest);
}

bool Value::asDouble(double& out) const {
    if (auto* b = get<bool>()) return out = *b ? 1.0 : 0.0, true;
    if (auto* i = get<std::int64_t>()) return out = static_cast<double>(*i), true;
    if (auto* d = get<double>()) return out = *d, true;
    if (auto* a = get<NumArray>(); a && a->data.size() == 1) return out = a->data[0], true;
    return false;
}

bool Value::asBool(bool& out) const {
    double d;
    if (!asDouble(d)) return false;
    out = d != 0.0;
    return true;
}

bool Value::asString(std::string& out) const {
    if (auto* s = get<std::string>()) return out = *s, true;
    if (auto* t = get<Token>()) return out = t->str, true;
    if (auto* a = get<AssetPath>()) return out = a->authored, true;
    return false;
}

std::vector<std::string> Value::asStringList() const {
    std::vector<std::string> out;
    std::string s;
    if (asString(s)) {
        out.push_back(s);
    } else if (auto* l = get<List>()) {
        for (const auto& item : l->items)
            if (item.asString(s)) out.push_back(s);
    }
    return out;
}

const Dictionary* Value::dictionary() const {
    auto* d = get<std::shared_ptr<const Dictionary>>();
    return d ? d->get() : nullptr;
}
const ListOp* Value::listOp() const {
    auto* d = get<std::shared_ptr<const ListOp>>();
    return d ? d->get() : nullptr;
}
const TimeSamples* Value::timeSamples() const {
    auto* d = get<std::shared_ptr<const TimeSamples>>();
    return d ? d->get() : nullptr;
}

std::string Value::typeLabel() const {
    static const char* names[] = {"None",  "bool",  "int",   "double",    "string",
                                  "token", "asset", "path",  "numbers",   "list",
                                  "reference", "dictionary", "timeSamples", "listOp", "lazy"};
    return names[resolved().v.index()];
}

bool valuesEqual(const Value& lazyA, const Value& lazyB) {
    const Value& a = lazyA.resolved();
    const Value& b = lazyB.resolved();
    if (a.v.index() != b.v.index()) {
        std::string sa, sb;
        if (a.asString(sa) && b.asString(sb)) return sa == sb;
        return false;
    }
    if (auto* p = a.get<SdfPath>()) return *p == *b.get<SdfPath>();
    if (auto* t = a.get<Token>()) return *t == *b.get<Token>();
    if (auto* s = a.get<std::string>()) return *s == *b.get<std::string>();
    if (auto* r = a.get<Reference>()) return *r == *b.get<Reference>();
    if (auto* x = a.get<AssetPath>()) return *x == *b.get<AssetPath>();
    if (auto* i = a.get<std::int64_t>()) return *i == *b.get<std::int64_t>();
    if (auto* d = a.get<double>()) return *d == *b.get<double>();
    if (auto* n = a.get<NumArray>()) return n->data == b.get<NumArray>()->data;
    return false;
}

ValueList applyListOp(const ListOp& op, const ValueList& weaker) {
    if (op.isExplicit) return op.explicitItems;
    auto contains = [](const ValueList& list, const Value& v) {
        return std::any_of(list.begin(), list.end(), [&](const Value& x) { return valuesEqual(x, v); });
    };
    ValueList result;
    for (const auto& v : weaker)
        if (!contains(op.deleted, v) && !contains(op.prepended, v) && !contains(op.appended, v))
            result.push_back(v);
    for (const auto& v : op.added)
        if (!contains(result, v) && !contains(op.deleted, v)) result.push_back(v);
    ValueList out;
    for (const auto& v : op.prepended)
        if (!contains(out, v)) out.push_back(v);
    for (const auto& v : result) out.push_back(v);
    for (const auto& v : op.appended) {
        if (contains(out, v)) continue;
        out.push_back(v);
    }
    return out;
}

}  // namespace heliograph::usd
