// USD values and scene paths as the layer model stores them. The shape follows the binary crate
// (a field is a token name plus a typed value) so a USDC reader can fill the same structures.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace heliograph::usd {

// An Sdf scene path kept as text: "/World/Geo{lod=high}Mesh.points". Prim names cannot contain
// '.', '{' or '/', so the string form is unambiguous and cheap to compare.
class SdfPath {
public:
    SdfPath() = default;
    explicit SdfPath(std::string text) : text_(std::move(text)) {}
    static SdfPath absoluteRoot() { return SdfPath("/"); }

    const std::string& str() const { return text_; }
    bool empty() const { return text_.empty(); }
    bool isAbsoluteRoot() const { return text_ == "/"; }
    bool isAbsolute() const { return !text_.empty() && text_[0] == '/'; }
    bool isPropertyPath() const;
    bool hasVariantSelection() const { return text_.find('{') != std::string::npos; }

    SdfPath appendChild(std::string_view name) const;
    SdfPath appendProperty(std::string_view name) const;
    SdfPath appendVariantSelection(std::string_view set, std::string_view selection) const;
    SdfPath primPath() const;       // drops ".property"
    std::string propertyName() const;  // after the '.', or empty
    SdfPath parent() const;         // prim parent; "/" for root prims
    std::string name() const;       // last prim name (or property name for property paths)
    SdfPath stripVariantSelections() const;  // "/A{v=s}B" -> "/A/B"
    int depth() const;              // number of prim names: "/" 0, "/A" 1

    bool hasPrefix(const SdfPath& prefix) const;
    SdfPath replacePrefix(const SdfPath& oldPrefix, const SdfPath& newPrefix) const;
    // Makes a relative path ("../x", "x/y", ".prop") absolute against `anchor` (a prim path).
    SdfPath makeAbsolute(const SdfPath& anchor) const;

    bool operator==(const SdfPath& o) const { return text_ == o.text_; }
    bool operator!=(const SdfPath& o) const { return text_ != o.text_; }
    bool operator<(const SdfPath& o) const { return text_ < o.text_; }

private:
    std::string text_;
};

struct Value;
using ValueList = std::vector<Value>;
struct Dictionary;
struct TimeSamples;
struct ListOp;
struct LazyValue;

struct Token {
    std::string str;
    bool operator==(const Token& o) const { return str == o.str; }
};
struct AssetPath {
    std::string authored;  // as written between the @s
    bool operator==(const AssetPath& o) const { return authored == o.authored; }
};
// A reference or payload list item. `line`/`column` locate it in the authoring layer (0: unknown).
struct Reference {
    std::string assetPath;  // empty: internal reference
    SdfPath primPath;       // empty: the target layer's defaultPrim
    double offset = 0.0;
    double scale = 1.0;
    int line = 0;
    int column = 0;
    bool operator==(const Reference& o) const {
        return assetPath == o.assetPath && primPath == o.primPath;
    }
};
// Numbers, tuples of numbers and arrays of either, flattened: `width` numbers per element
// (float3[] -> 3, matrix4d -> 16). `tuple` distinguishes "(1,2,3)" from "[(1,2,3)]".
struct NumArray {
    std::vector<double> data;
    int width = 1;
    bool tuple = false;
    bool integral = true;  // every number was written without '.', exponent, inf or nan
    std::size_t size() const { return width ? data.size() / width : 0; }
};
// A non-numeric list "[...]" or tuple "(...)".
struct List {
    ValueList items;
    bool tuple = false;
};

struct Value {
    // monostate is the value block `None`. A LazyValue (crate arrays) stands for the value it
    // decodes to: every accessor below sees that value, never the LazyValue.
    std::variant<std::monostate, bool, std::int64_t, double, std::string, Token, AssetPath, SdfPath,
                 NumArray, List, Reference, std::shared_ptr<const Dictionary>,
                 std::shared_ptr<const TimeSamples>, std::shared_ptr<const ListOp>,
                 std::shared_ptr<const LazyValue>>
        v;

    Value() = default;
    template <typename T>
    Value(T x) : v(std::move(x)) {}

    // This value, or the one a LazyValue decodes to (which may throw InputError).
    const Value& resolved() const;
    bool isNone() const { return std::holds_alternative<std::monostate>(resolved().v); }
    template <typename T>
    const T* get() const { return std::get_if<T>(&resolved().v); }

    // Lenient accessors for what the schema readers need.
    bool asDouble(double& out) const;               // bool/int/double/1-number NumArray
    bool asString(std::string& out) const;          // string, token or asset path text
    bool asBool(bool& out) const;
    const NumArray* numbers() const { return get<NumArray>(); }
    std::vector<std::string> asStringList() const;  // token[]/string[]/single string
    const Dictionary* dictionary() const;
    const ListOp* listOp() const;
    const TimeSamples* timeSamples() const;
    std::string typeLabel() const;  // for diagnostics
};

// A value read from a file only when first asked for (a crate layer's numeric arrays). resolve()
// decodes once, is safe to call from several threads, and throws InputError naming the file
// when the bytes turn out corrupt.
struct LazyValue {
    virtual ~LazyValue() = default;
    virtual const Value& resolve() const = 0;
};

inline const Value& Value::resolved() const {
    if (auto* lazy = std::get_if<std::shared_ptr<const LazyValue>>(&v)) return (*lazy)->resolve();
    return *this;
}

struct Dictionary {
    std::map<std::string, Value> entries;
    const Value* find(const std::string& key) const {
        auto it = entries.find(key);
        return it == entries.end() ? nullptr : &it->second;
    }
};

struct TimeSample {
    double time;
    Value value;
};
struct TimeSamples {
    std::vector<TimeSample> samples;  // sorted by time
};

// SdfListOp: either explicit items, or prepend/append/delete edits over weaker opinions.
struct ListOp {
    bool isExplicit = false;
    ValueList explicitItems;
    ValueList prepended;
    ValueList appended;
    ValueList deleted;
    ValueList added;    // legacy "add": appended when absent
    ValueList ordered;  // "reorder": kept, not applied
};

// Applies `stronger` over a composed `weaker` list (SdfListOp::ApplyOperations semantics).
ValueList applyListOp(const ListOp& stronger, const ValueList& weaker);
bool valuesEqual(const Value& a, const Value& b);

}  // namespace heliograph::usd
