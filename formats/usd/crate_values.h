// Crate values: a field's 64-bit ValueRep (OU crateFile.h: array, inlined and compressed bits, an
// 8-bit type, a 48-bit payload that is either the value itself or its file offset) turned into
// the layer model's Value, shaped as the usda parser shapes the same text: numbers as int64 or
// double, tuples and arrays as NumArray (quaternions real part first, matrices row by row),
// tokens and strings as std::string, token/string arrays as List, list ops as ListOp, payloads as
// References. Numeric arrays are not read here: they become LazyValues decoded on first use
// (crate_arrays.cpp), so a layer opens without touching the bulk of its data.
#pragma once

#include "formats/usd/crate_sections.h"
#include "formats/usd/value.h"

#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

namespace heliograph::usd {

class CrateCursor;

// OU crateDataTypes.h (the numbers are the file format).
enum class CrateType : std::uint8_t {
    Invalid = 0, Bool, UChar, Int, UInt, Int64, UInt64, Half, Float, Double, String, Token, AssetPath,
    Matrix2d, Matrix3d, Matrix4d, Quatd, Quatf, Quath, Vec2d, Vec2f, Vec2h, Vec2i, Vec3d, Vec3f, Vec3h,
    Vec3i, Vec4d, Vec4f, Vec4h, Vec4i, Dictionary, TokenListOp, StringListOp, PathListOp,
    ReferenceListOp, IntListOp, Int64ListOp, UIntListOp, UInt64ListOp, PathVector, TokenVector,
    Specifier, Permission, Variability, VariantSelectionMap, TimeSamples, Payload, DoubleVector,
    LayerOffsetVector, StringVector, ValueBlock, Value, UnregisteredValue, UnregisteredValueListOp,
    PayloadListOp, TimeCode, PathExpression, Relocates, Spline, AnimationBlock
};

struct ValueRep {
    std::uint64_t bits = 0;
    bool isArray() const { return bits >> 63 & 1; }
    bool isInlined() const { return bits >> 62 & 1; }
    bool isCompressed() const { return bits >> 61 & 1; }
    bool isArrayEdit() const { return bits >> 60 & 1; }
    CrateType type() const { return static_cast<CrateType>(bits >> 48 & 0xff); }
    std::uint64_t payload() const { return bits & ((1ull << 48) - 1); }
    std::uint32_t inlinedBits() const { return static_cast<std::uint32_t>(bits); }
};

// The numeric types: how many components an element has and how each is stored.
enum class CrateScalar { UInt8, Int32, UInt32, Int64, UInt64, Half, Float, Double };
struct CrateNumeric {
    int components = 1;
    CrateScalar scalar = CrateScalar::Double;
    bool quaternion = false;  // stored i, j, k, real; the layer model (like usda) has real first
    bool matrix = false;
};
// nullptr for types that are not numbers (strings, tokens, dictionaries, ...). Bool is not
// numeric here: usda arrays of bools are lists.
const CrateNumeric* crateNumeric(CrateType type);

// A numeric scalar or tuple (inlined or at its offset).
Value decodeCrateNumber(const CrateData& data, ValueRep rep, const CrateNumeric& numeric);
// A numeric array, read now (the lazy arrays call this). Counts bytes of array data decoded.
Value decodeCrateNumericArray(const CrateData& data, ValueRep rep, const CrateNumeric& numeric);
std::shared_ptr<const LazyValue> lazyCrateArray(std::shared_ptr<const CrateData> data, ValueRep rep,
                                               const CrateNumeric& numeric);
// At the cursor: the element count of an array (after the rank word of files before 0.5.0).
std::uint64_t readCrateArrayCount(CrateCursor& at, const CrateVersion& version);

// Decodes the values of one file. Values that are not numeric arrays are read when decoded and
// remembered by ValueRep (crate deduplicates values, so many fields share one rep).
class CrateValueReader {
public:
    explicit CrateValueReader(const CrateFile& file);
    Value decode(std::uint64_t rep);
    // A TokenVector field (primChildren, properties, ...) as names.
    std::vector<std::string> names(std::uint64_t rep);

private:
    friend struct CrateComposite;
    Value decodeNew(ValueRep rep);
    Value decodeInlined(ValueRep rep);
    Value decodeAt(ValueRep rep, CrateCursor& at);
    void spend(std::uint64_t items);

    const CrateFile& file_;
    std::unordered_map<std::uint64_t, Value> memo_;
    std::vector<std::uint64_t> active_;  // reps being decoded: a value may not contain itself
    std::uint64_t budget_;               // items left to decode (see spend)
};

}  // namespace heliograph::usd
