// Numeric crate values: scalars and tuples, inlined or at their offset (OU crateValueInliners.h),
// and arrays, plain or compressed (OU _ReadPossiblyCompressedArray: integer arrays of 16 or more
// elements in the integer coding from 0.5.0; half/float/double arrays from 0.6.0 either as
// integers ('i') or as a lookup table with coded indices ('t')). Arrays are decoded on first use.
#include "formats/usd/crate_codec.h"
#include "formats/usd/crate_cursor.h"
#include "formats/usd/crate_values.h"
#include "pipeline/core/error.h"

#include <Imath/half.h>

#include <limits>
#include <mutex>

namespace heliograph::usd {

namespace {

constexpr std::uint64_t kMinCompressedArray = 16;  // OU MinCompressedArraySize

std::size_t scalarBytes(CrateScalar s) {
    switch (s) {
    case CrateScalar::UInt8: return 1;
    case CrateScalar::Half: return 2;
    case CrateScalar::Int32:
    case CrateScalar::UInt32:
    case CrateScalar::Float: return 4;
    default: return 8;
    }
}

bool integral(CrateScalar s) {
    return s != CrateScalar::Half && s != CrateScalar::Float && s != CrateScalar::Double;
}

template <typename T>
T load(const char* p) {
    T v;
    std::memcpy(&v, p, sizeof(T));
    return v;
}

double scalarAt(const char* p, CrateScalar s) {
    switch (s) {
    case CrateScalar::UInt8: return static_cast<unsigned char>(*p);
    case CrateScalar::Int32: return load<std::int32_t>(p);
    case CrateScalar::UInt32: return load<std::uint32_t>(p);
    case CrateScalar::Int64: return static_cast<double>(load<std::int64_t>(p));
    case CrateScalar::UInt64: return static_cast<double>(load<std::uint64_t>(p));
    case CrateScalar::Half: return imath_half_to_float(load<std::uint16_t>(p));
    case CrateScalar::Float: return load<float>(p);
    case CrateScalar::Double: return load<double>(p);
    }
    return 0.0;
}

// Converts `count` elements of raw bytes into numbers, quaternions reordered real part first.
void appendElements(std::string_view raw, const CrateNumeric& n, std::uint64_t count, std::vector<double>& out) {
    const std::size_t bytes = scalarBytes(n.scalar);
    const std::size_t at = out.size();
    out.resize(at + count * n.components);
    double* o = out.data() + at;
    for (std::uint64_t i = 0; i < count * n.components; ++i) o[i] = scalarAt(raw.data() + i * bytes, n.scalar);
    if (n.quaternion)
        for (std::uint64_t e = 0; e < count; ++e) {
            double* q = o + 4 * e;
            const double real = q[3];
            q[3] = q[2], q[2] = q[1], q[1] = q[0], q[0] = real;
        }
}

// The elements that are not inlined: `count` of them at the cursor, uncompressed.
void readRaw(CrateCursor& at, const CrateNumeric& n, std::uint64_t count, std::vector<double>& out) {
    const std::uint64_t elementBytes = scalarBytes(n.scalar) * n.components;
    at.fits(count, elementBytes, "array");
    appendElements(at.take(count * elementBytes, "array"), n, count, out);
}

// An int, uint, int64 or uint64 array in the integer coding.
// The count is only trusted once the decoder has bounded it by the compressed size (a corrupt
// count must not reach reserve: the fuzzer found one asking for 2^59 doubles).
void readCodedIntegers(CrateCursor& at, CrateScalar s, std::uint64_t count, std::vector<double>& out) {
    if (s == CrateScalar::Int32 || s == CrateScalar::UInt32) {
        const std::vector<std::uint32_t> xs = readCompressedInts32(at, count, "compressed integer array");
        out.reserve(xs.size());
        for (std::uint32_t x : xs)
            out.push_back(s == CrateScalar::Int32 ? static_cast<double>(static_cast<std::int32_t>(x)) : x);
    } else {
        const std::vector<std::uint64_t> xs = readCompressedInts64(at, count, "compressed integer array");
        out.reserve(xs.size());
        for (std::uint64_t x : xs)
            out.push_back(s == CrateScalar::Int64 ? static_cast<double>(static_cast<std::int64_t>(x))
                                                  : static_cast<double>(x));
    }
}

// A half, float or double array stored as integers or as a lookup table.
void readCodedFloats(CrateCursor& at, const CrateNumeric& n, std::uint64_t count, std::vector<double>& out) {
    const char code = at.read<char>("compressed float array code");
    if (code == 'i') {
        for (std::uint32_t x : readCompressedInts32(at, count, "compressed float array"))
            out.push_back(static_cast<std::int32_t>(x));
    } else if (code == 't') {
        const std::uint32_t lutSize = at.read<std::uint32_t>("float lookup table size");
        std::vector<double> lut;
        readRaw(at, n, lutSize, lut);
        std::vector<std::uint32_t> indexes = readCompressedInts32(at, count, "float lookup table indices");
        out.reserve(count);
        for (std::uint32_t i : indexes) {
            // OU indexes the table unchecked; an index past it is a corrupt file here.
            if (i >= lut.size()) crateCorrupt(fmt::format("float lookup table index {} of {}", i, lut.size()));
            out.push_back(lut[i]);
        }
    } else {
        crateCorrupt(fmt::format("unknown compressed float array code {}", static_cast<int>(code)));
    }
}

class LazyArray final : public LazyValue {
public:
    LazyArray(std::shared_ptr<const CrateData> data, ValueRep rep, const CrateNumeric& numeric)
        : data_(std::move(data)), rep_(rep), numeric_(numeric) {}
    const Value& resolve() const override {
        std::call_once(once_, [this] {
            try {
                value_ = decodeCrateNumericArray(*data_, rep_, numeric_);
            } catch (const CrateFormatError& e) {
                throw InputError(data_->identifier, crateErrorMessage(e));
            }
        });
        return value_;
    }

private:
    std::shared_ptr<const CrateData> data_;
    ValueRep rep_;
    CrateNumeric numeric_;
    mutable std::once_flag once_;
    mutable Value value_;
};

}  // namespace

const CrateNumeric* crateNumeric(CrateType type) {
    using S = CrateScalar;
    static const CrateNumeric uchar{1, S::UInt8}, i32{1, S::Int32}, u32{1, S::UInt32}, i64{1, S::Int64},
        u64{1, S::UInt64}, f16{1, S::Half}, f32{1, S::Float}, f64{1, S::Double};
    static const CrateNumeric m2{4, S::Double, false, true}, m3{9, S::Double, false, true}, m4{16, S::Double, false, true};
    static const CrateNumeric qd{4, S::Double, true}, qf{4, S::Float, true}, qh{4, S::Half, true};
    static const CrateNumeric v2d{2, S::Double}, v2f{2, S::Float}, v2h{2, S::Half}, v2i{2, S::Int32};
    static const CrateNumeric v3d{3, S::Double}, v3f{3, S::Float}, v3h{3, S::Half}, v3i{3, S::Int32};
    static const CrateNumeric v4d{4, S::Double}, v4f{4, S::Float}, v4h{4, S::Half}, v4i{4, S::Int32};
    switch (type) {
    case CrateType::UChar: return &uchar;
    case CrateType::Int: return &i32;
    case CrateType::UInt: return &u32;
    case CrateType::Int64: return &i64;
    case CrateType::UInt64: return &u64;
    case CrateType::Half: return &f16;
    case CrateType::Float: return &f32;
    case CrateType::Double:
    case CrateType::TimeCode: return &f64;
    case CrateType::Matrix2d: return &m2;
    case CrateType::Matrix3d: return &m3;
    case CrateType::Matrix4d: return &m4;
    case CrateType::Quatd: return &qd;
    case CrateType::Quatf: return &qf;
    case CrateType::Quath: return &qh;
    case CrateType::Vec2d: return &v2d;
    case CrateType::Vec2f: return &v2f;
    case CrateType::Vec2h: return &v2h;
    case CrateType::Vec2i: return &v2i;
    case CrateType::Vec3d: return &v3d;
    case CrateType::Vec3f: return &v3f;
    case CrateType::Vec3h: return &v3h;
    case CrateType::Vec3i: return &v3i;
    case CrateType::Vec4d: return &v4d;
    case CrateType::Vec4f: return &v4f;
    case CrateType::Vec4h: return &v4h;
    case CrateType::Vec4i: return &v4i;
    default: return nullptr;
    }
}

std::uint64_t readCrateArrayCount(CrateCursor& at, const CrateVersion& version) {
    if (version < CrateVersion{0, 5, 0}) at.read<std::uint32_t>("array rank");  // OU: read and discarded
    if (version < CrateVersion{0, 7, 0}) return at.read<std::uint32_t>("array size");
    return at.read<std::uint64_t>("array size");
}

namespace {
// A 64-bit integer at its offset, exactly; uint64 values past int64 are kept as doubles, as the
// usda parser keeps them.
Value exactInteger(const CrateData& data, ValueRep rep, CrateScalar s) {
    CrateCursor at(data.bytes.data, rep.payload());
    if (s == CrateScalar::Int64) return at.read<std::int64_t>("int64");
    const auto u = at.read<std::uint64_t>("uint64");
    if (u > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) return static_cast<double>(u);
    return static_cast<std::int64_t>(u);
}
}  // namespace

Value decodeCrateNumber(const CrateData& data, ValueRep rep, const CrateNumeric& n) {
    const std::size_t bytes = scalarBytes(n.scalar) * n.components;
    if (n.components == 1 && bytes == 8 && integral(n.scalar) && !rep.isInlined())
        return exactInteger(data, rep, n.scalar);
    std::vector<double> numbers;
    // The inlined bits, padded so a reader of any scalar stays inside the buffer.
    char inBytes[8] = {};
    const std::uint32_t in = rep.inlinedBits();
    std::memcpy(inBytes, &in, sizeof(in));
    if (bytes <= 4) {
        // Types of at most 4 bytes are always inlined, as raw bytes (OU _IsAlwaysInlined).
        appendElements(std::string_view(inBytes, bytes), n, 1, numbers);
    } else if (rep.isInlined()) {
        if (n.quaternion) crateCorrupt("an inlined quaternion (crate never inlines them)");
        if (n.components == 1) {
            // Doubles inlined as floats, 64-bit integers as 32-bit ones.
            const CrateScalar small = n.scalar == CrateScalar::Double ? CrateScalar::Float
                                      : n.scalar == CrateScalar::Int64 ? CrateScalar::Int32
                                                                       : CrateScalar::UInt32;
            numbers.push_back(scalarAt(inBytes, small));
        } else if (n.matrix) {
            // Diagonal matrices: the diagonal as int8s, zeros elsewhere.
            const int dim = n.components == 4 ? 2 : n.components == 9 ? 3 : 4;
            numbers.assign(n.components, 0.0);
            for (int i = 0; i < dim; ++i) numbers[i * dim + i] = static_cast<std::int8_t>(inBytes[i]);
        } else {
            // Vectors whose components are all int8s.
            for (int i = 0; i < n.components; ++i) numbers.push_back(static_cast<std::int8_t>(inBytes[i]));
        }
    } else {
        CrateCursor at(data.bytes.data, rep.payload());
        readRaw(at, n, 1, numbers);
    }
    if (n.components == 1) {
        if (integral(n.scalar)) return static_cast<std::int64_t>(numbers[0]);
        return numbers[0];
    }
    NumArray a;
    a.data = std::move(numbers);
    a.width = n.components;
    a.tuple = true;
    a.integral = integral(n.scalar);
    return a;
}

Value decodeCrateNumericArray(const CrateData& data, ValueRep rep, const CrateNumeric& n) {
    NumArray a;
    a.width = n.components;
    a.integral = integral(n.scalar);
    if (rep.payload() == 0) return a;  // the empty array
    CrateCursor at(data.bytes.data, rep.payload());
    const CrateVersion& v = data.version;
    const std::uint64_t count = readCrateArrayCount(at, v);
    const bool coded = rep.isCompressed() && n.components == 1 && count >= kMinCompressedArray;
    const bool codedInts = coded && integral(n.scalar) && n.scalar != CrateScalar::UInt8 && !(v < CrateVersion{0, 5, 0});
    const bool codedFloats = coded && !integral(n.scalar) && !(v < CrateVersion{0, 6, 0});
    if (codedInts)
        readCodedIntegers(at, n.scalar, count, a.data);
    else if (codedFloats)
        readCodedFloats(at, n, count, a.data);
    else
        readRaw(at, n, count, a.data);
    return a;
}

std::shared_ptr<const LazyValue> lazyCrateArray(std::shared_ptr<const CrateData> data, ValueRep rep,
                                               const CrateNumeric& numeric) {
    return std::make_shared<const LazyArray>(std::move(data), rep, numeric);
}

}  // namespace heliograph::usd
