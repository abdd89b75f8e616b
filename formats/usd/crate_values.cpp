// ValueRep → Value for everything but numeric arrays (crate_arrays.cpp): inlined values, strings
// and tokens, dictionaries, list ops, vectors, time samples, references and payloads (OU
// CrateFile::_Reader::Read and its specialisations, in the order they read the stream).
#include "formats/usd/crate_values.h"

#include "formats/usd/crate_cursor.h"

#include <algorithm>

namespace heliograph::usd {

namespace {
constexpr std::size_t kMaxValueNesting = 64;

bool alwaysInlined(CrateType t) {
    switch (t) {
    case CrateType::Bool:
    case CrateType::String:
    case CrateType::Token:
    case CrateType::AssetPath:
    case CrateType::Specifier:
    case CrateType::Permission:
    case CrateType::Variability:
    case CrateType::ValueBlock: return true;
    default: return false;
    }
}

// Types whose ValueReps may carry the array bit (OU crateDataTypes.h, SUPPORTSARRAY).
bool supportsArray(CrateType t) {
    return (t >= CrateType::Bool && t <= CrateType::Vec4i) || t == CrateType::TimeCode || t == CrateType::PathExpression;
}

template <typename F>
ValueList readVector(CrateCursor& at, std::uint64_t minItemBytes, const char* what, F&& item) {
    const std::uint64_t count = at.fits(at.read<std::uint64_t>(what), minItemBytes, what);
    ValueList items;
    items.reserve(count);
    for (std::uint64_t i = 0; i < count; ++i) items.push_back(item());
    return items;
}

List list(ValueList items) {
    List l;
    l.items = std::move(items);
    return l;
}
}  // namespace

// What decodes the composite values, with access to the reader's tables and memo.
struct CrateComposite {
    CrateValueReader& r;
    const CrateFile& f;

    std::string string(CrateCursor& at) { return f.string(at.read<std::uint32_t>("string index")); }
    std::string token(CrateCursor& at) { return f.token(at.read<std::uint32_t>("token index")); }
    SdfPath path(CrateCursor& at) {
        const std::uint32_t i = at.read<std::uint32_t>("path index");
        if (i >= f.paths.size()) crateCorrupt(fmt::format("path index {} of {}", i, f.paths.size()));
        return f.paths[i].path;
    }
    // OU Read<VtValue>: an offset (from where it is stored) to the value's rep.
    Value vtValue(CrateCursor& at) {
        const std::uint64_t start = at.tell();
        const auto jump = at.read<std::int64_t>("value offset");
        if (jump < 0 && static_cast<std::uint64_t>(-(jump + 1)) >= start)
            crateCorrupt(fmt::format("a value offset {} at byte {} leaves the file", jump, start));
        at.seek(start + static_cast<std::uint64_t>(jump));  // wraps to start - |jump| when negative
        return r.decode(at.read<std::uint64_t>("value"));
    }
    std::shared_ptr<const Dictionary> dictionary(CrateCursor& at) {
        auto d = std::make_shared<Dictionary>();
        const std::uint64_t count = at.fits(at.read<std::uint64_t>("dictionary size"), 12, "dictionary");
        for (std::uint64_t i = 0; i < count; ++i) {
            r.spend(1);
            std::string key = string(at);
            d->entries[key] = vtValue(at);
        }
        return d;
    }
    std::shared_ptr<const Dictionary> variantSelections(CrateCursor& at) {
        auto d = std::make_shared<Dictionary>();
        const std::uint64_t count = at.fits(at.read<std::uint64_t>("variant selections"), 8, "variant selections");
        r.spend(count);
        for (std::uint64_t i = 0; i < count; ++i) {
            std::string key = string(at);
            d->entries[key] = string(at);
        }
        return d;
    }
    Reference reference(CrateCursor& at) {
        Reference ref;
        ref.assetPath = string(at);
        ref.primPath = path(at);
        ref.offset = at.read<double>("layer offset");
        ref.scale = at.read<double>("layer scale");
        dictionary(at);  // customData: read (its values may be corrupt too), then dropped as usda does
        return ref;
    }
    // Payloads carry a layer offset from 0.8.0 (OU Read<SdfPayload>).
    Reference payload(CrateCursor& at) {
        Reference ref;
        ref.assetPath = string(at);
        ref.primPath = path(at);
        if (!(f.version < CrateVersion{0, 8, 0})) {
            ref.offset = at.read<double>("layer offset");
            ref.scale = at.read<double>("layer scale");
        }
        return ref;
    }
    // OU _ListOpHeader bits, then the item lists in this order.
    template <typename F>
    std::shared_ptr<const ListOp> listOp(CrateCursor& at, std::uint64_t minItemBytes, F&& item) {
        auto op = std::make_shared<ListOp>();
        const auto bits = at.read<std::uint8_t>("list op header");
        op->isExplicit = bits & 1;
        auto items = [&](ValueList& out) {
            out = readVector(at, minItemBytes, "list op", item);
            r.spend(out.size());
        };
        if (bits & 2) items(op->explicitItems);
        if (bits & 4) items(op->added);
        if (bits & 32) items(op->prepended);
        if (bits & 64) items(op->appended);
        if (bits & 8) items(op->deleted);
        if (bits & 16) items(op->ordered);
        return op;
    }
    template <typename T>
    Value integerListOp(CrateCursor& at) {
        return listOp(at, sizeof(T), [&] { return Value(static_cast<std::int64_t>(at.read<T>("list op item"))); });
    }
    std::vector<double> times(std::uint64_t rep) {
        Value v = r.decode(rep);
        const NumArray* a = v.get<NumArray>();
        if (!a || a->width != 1) crateCorrupt("time samples whose times are not a list of doubles");
        return a->data;
    }
    // OU Read<TimeSamples>: an offset to the times' rep, an offset to the value count and reps.
    std::shared_ptr<const TimeSamples> timeSamples(CrateCursor& at) {
        auto skip = [&] {
            const std::uint64_t start = at.tell();
            const auto jump = at.read<std::int64_t>("time samples offset");
            if (jump < 0 || static_cast<std::uint64_t>(jump) > at.size() - start)
                crateCorrupt(fmt::format("a time samples offset {} at byte {} leaves the file", jump, start));
            at.seek(start + static_cast<std::uint64_t>(jump));
        };
        skip();
        std::vector<double> t = times(at.read<std::uint64_t>("time samples times"));
        skip();
        const std::uint64_t count = at.fits(at.read<std::uint64_t>("time samples count"), 8, "time samples");
        if (count != t.size()) crateCorrupt(fmt::format("{} sample times but {} sample values", t.size(), count));
        r.spend(count);
        auto ts = std::make_shared<TimeSamples>();
        ts->samples.reserve(count);
        for (std::uint64_t i = 0; i < count; ++i) ts->samples.push_back({t[i], r.decode(at.read<std::uint64_t>("sample"))});
        std::stable_sort(ts->samples.begin(), ts->samples.end(),
                         [](const TimeSample& a, const TimeSample& b) { return a.time < b.time; });
        return ts;
    }
    // Arrays of the non-numeric element types.
    Value array(ValueRep rep) {
        if (rep.payload() == 0) return List{};
        CrateCursor at(f.data->bytes.data, rep.payload());
        const std::uint64_t count = at.fits(readCrateArrayCount(at, f.version), rep.type() == CrateType::Bool ? 1 : 4, "array");
        r.spend(count);
        ValueList items;
        items.reserve(count);
        for (std::uint64_t i = 0; i < count; ++i) {
            switch (rep.type()) {
            case CrateType::Bool: items.push_back(at.read<std::uint8_t>("bool") != 0); break;
            case CrateType::Token: items.push_back(token(at)); break;
            case CrateType::AssetPath: items.push_back(AssetPath{string(at)}); break;
            default: items.push_back(string(at)); break;  // string, pathExpression
            }
        }
        return list(std::move(items));
    }
};

CrateValueReader::CrateValueReader(const CrateFile& file)
    : file_(file), budget_(4ull * 1024 * 1024 + 64 * file.data->bytes.data.size()) {}

void CrateValueReader::spend(std::uint64_t items) {
    // Crate shares values between fields, so a small file can name the same big value many
    // times; this bounds what decoding one file may build.
    if (items > budget_) crateCorrupt("the values expand to more items than a file of this size can hold");
    budget_ -= items;
}

Value CrateValueReader::decode(std::uint64_t bits) {
    const ValueRep rep{bits};
    const CrateType type = rep.type();
    if (type == CrateType::Invalid || type > CrateType::AnimationBlock)
        crateCorrupt(fmt::format("unknown value type {}", static_cast<int>(type)));
    if (rep.isArrayEdit()) crateCorrupt("an array edit (crate 0.14.0) in an older file");
    const bool array = rep.isArray() && supportsArray(type);
    if (const CrateNumeric* n = crateNumeric(type)) {
        if (!array) return decodeCrateNumber(*file_.data, rep, *n);
        if (rep.payload() == 0) return decodeCrateNumericArray(*file_.data, rep, *n);  // empty
    } else if (!array && (alwaysInlined(type) || rep.isInlined())) {
        return decodeInlined(rep);
    }
    if (auto it = memo_.find(bits); it != memo_.end()) return it->second;
    if (std::find(active_.begin(), active_.end(), bits) != active_.end())
        crateCorrupt(fmt::format("a value at byte {} contains itself", rep.payload()));
    if (active_.size() >= kMaxValueNesting) crateCorrupt(fmt::format("values nest deeper than {}", kMaxValueNesting));
    active_.push_back(bits);
    Value v = decodeNew(rep);
    active_.pop_back();
    return memo_.emplace(bits, std::move(v)).first->second;
}

Value CrateValueReader::decodeInlined(ValueRep rep) {
    const std::uint32_t x = rep.inlinedBits();
    switch (rep.type()) {
    case CrateType::Bool: return (x & 0xff) != 0;
    case CrateType::String: return file_.string(x);
    case CrateType::Token: return file_.token(x);
    case CrateType::AssetPath: return AssetPath{file_.token(x)};
    case CrateType::Specifier: return Token{x == 0 ? "def" : x == 1 ? "over" : "class"};
    case CrateType::Permission: return Token{x == 0 ? "public" : "private"};
    // OU reads the legacy "config" variability (2) as uniform.
    case CrateType::Variability: return Token{x == 0 ? "varying" : "uniform"};
    case CrateType::Dictionary: return std::shared_ptr<const Dictionary>(std::make_shared<Dictionary>());
    case CrateType::TimeSamples: return std::shared_ptr<const TimeSamples>(std::make_shared<TimeSamples>());
    case CrateType::TokenListOp:
    case CrateType::StringListOp:
    case CrateType::PathListOp:
    case CrateType::ReferenceListOp:
    case CrateType::PayloadListOp:
    case CrateType::IntListOp:
    case CrateType::Int64ListOp:
    case CrateType::UIntListOp:
    case CrateType::UInt64ListOp:
    case CrateType::UnregisteredValueListOp: return std::shared_ptr<const ListOp>(std::make_shared<ListOp>());
    case CrateType::PathVector:
    case CrateType::TokenVector:
    case CrateType::StringVector:
    case CrateType::LayerOffsetVector:
    case CrateType::Relocates: return List{};
    case CrateType::DoubleVector: return NumArray{{}, 1, false, false};
    case CrateType::Payload: return Reference{};
    case CrateType::PathExpression: return std::string();
    default: return Value{};  // a value block, or an empty VtValue (OU: a value-initialised object)
    }
}

Value CrateValueReader::decodeNew(ValueRep rep) {
    CrateComposite c{*this, file_};
    if (rep.isArray() && supportsArray(rep.type())) {
        if (const CrateNumeric* n = crateNumeric(rep.type())) return lazyCrateArray(file_.data, rep, *n);
        return c.array(rep);
    }
    CrateCursor at(file_.data->bytes.data, rep.payload());
    return decodeAt(rep, at);
}

Value CrateValueReader::decodeAt(ValueRep rep, CrateCursor& at) {
    CrateComposite c{*this, file_};
    auto strings = [&](auto read) { return list(readVector(at, 4, "vector", read)); };
    switch (rep.type()) {
    case CrateType::Dictionary: return c.dictionary(at);
    case CrateType::VariantSelectionMap: return c.variantSelections(at);
    case CrateType::TokenListOp: return c.listOp(at, 4, [&] { return Value(c.token(at)); });
    case CrateType::StringListOp: return c.listOp(at, 4, [&] { return Value(c.string(at)); });
    case CrateType::PathListOp: return c.listOp(at, 4, [&] { return Value(c.path(at)); });
    case CrateType::ReferenceListOp: return c.listOp(at, 32, [&] { return Value(c.reference(at)); });
    case CrateType::PayloadListOp: return c.listOp(at, 8, [&] { return Value(c.payload(at)); });
    case CrateType::UnregisteredValueListOp: return c.listOp(at, 16, [&] { return c.vtValue(at); });
    case CrateType::IntListOp: return c.integerListOp<std::int32_t>(at);
    case CrateType::UIntListOp: return c.integerListOp<std::uint32_t>(at);
    case CrateType::Int64ListOp: return c.integerListOp<std::int64_t>(at);
    case CrateType::UInt64ListOp: return c.integerListOp<std::uint64_t>(at);
    case CrateType::TokenVector: return strings([&] { return Value(c.token(at)); });
    case CrateType::StringVector: return strings([&] { return Value(c.string(at)); });
    case CrateType::PathVector: return strings([&] { return Value(c.path(at)); });
    case CrateType::DoubleVector: {
        ValueList l = readVector(at, 8, "vector", [&] { return Value(at.read<double>("double")); });
        NumArray a{{}, 1, false, false};
        for (auto& x : l) a.data.push_back(*x.get<double>());
        return a;
    }
    case CrateType::LayerOffsetVector:
        return list(readVector(at, 16, "layer offsets", [&] {
            NumArray a{{at.read<double>("layer offset"), at.read<double>("layer scale")}, 2, true, false};
            return Value(std::move(a));
        }));
    case CrateType::Relocates:
        return list(readVector(at, 8, "relocates", [&] {
            List pair;
            pair.tuple = true;
            pair.items.push_back(c.path(at));
            pair.items.push_back(c.path(at));
            return Value(std::move(pair));
        }));
    case CrateType::TimeSamples: return c.timeSamples(at);
    case CrateType::Payload: return c.payload(at);
    case CrateType::PathExpression: return c.string(at);
    case CrateType::Value:
    case CrateType::UnregisteredValue: return c.vtValue(at);
    case CrateType::Spline: crateCorrupt("a spline value (crate 0.12.0) in an older file");
    case CrateType::AnimationBlock: crateCorrupt("an animation block (crate 0.14.0) in an older file");
    default: crateCorrupt(fmt::format("a value of type {} where it cannot be", static_cast<int>(rep.type())));
    }
}

std::vector<std::string> CrateValueReader::names(std::uint64_t rep) {
    Value v = decode(rep);
    std::vector<std::string> out;
    const List* l = v.get<List>();
    if (!l) crateCorrupt("a child list that is not a list of names");
    for (const auto& item : l->items) {
        const std::string* s = item.get<std::string>();
        if (!s) crateCorrupt("a child list that is not a list of names");
        out.push_back(*s);
    }
    return out;
}

}  // namespace heliograph::usd
