#include "formats/usd/crate_codec.h"

#include <lz4.h>

#include <algorithm>

namespace heliograph::usd {

namespace {

// LZ4's largest block (LZ4_MAX_INPUT_SIZE): TfFastCompression splits longer input into chunks of
// this size.
constexpr std::uint64_t kMaxChunk = 0x7E000000;

// One LZ4 block into out[written..], at most `capacity` bytes.
std::uint64_t decompressBlock(std::string_view block, std::string& out, std::uint64_t capacity, const char* what) {
    if (block.size() > kMaxChunk) crateCorrupt(fmt::format("{}: an LZ4 block of {} bytes is too large", what, block.size()));
    capacity = std::min(capacity, kMaxChunk);
    std::size_t at = out.size();
    out.resize(at + capacity);
    int n = LZ4_decompress_safe(block.data(), out.data() + at, static_cast<int>(block.size()), static_cast<int>(capacity));
    if (n < 0) crateCorrupt(fmt::format("{}: corrupt LZ4 data (LZ4 error {})", what, n));
    out.resize(at + static_cast<std::size_t>(n));
    return static_cast<std::uint64_t>(n);
}

// The sizes of the integer coding for `count` integers of `width` bytes (OU _GetEncodedBufferSize).
std::uint64_t codesBytes(std::uint64_t count) { return (count * 2 + 7) / 8; }

template <typename U>
void decode(std::string_view encoded, U* out, std::uint64_t count, const char* what) {
    if (count == 0) return;
    using Small = std::conditional_t<sizeof(U) == 4, std::int8_t, std::int16_t>;
    using Medium = std::conditional_t<sizeof(U) == 4, std::int16_t, std::int32_t>;
    using Large = std::make_signed_t<U>;
    const std::uint64_t header = sizeof(U) + codesBytes(count);
    if (header > encoded.size())
        crateCorrupt(fmt::format("{}: {} coded integers need {} bytes of codes, the stream has {}", what, count, header,
                                 encoded.size()));
    U common;
    std::memcpy(&common, encoded.data(), sizeof(U));
    const unsigned char* codes = reinterpret_cast<const unsigned char*>(encoded.data()) + sizeof(U);
    std::uint64_t v = header;  // next variable-length value
    auto take = [&](auto type) -> U {
        using T = decltype(type);
        if (sizeof(T) > encoded.size() - v)
            crateCorrupt(fmt::format("{}: coded integers run past the end of their {} bytes", what, encoded.size()));
        T x;
        std::memcpy(&x, encoded.data() + v, sizeof(T));
        v += sizeof(T);
        return static_cast<U>(x);  // sign-extends, then wraps as the encoder's signed sums do
    };
    // Unsigned arithmetic: the same bits as the encoder's two's-complement differences, without
    // signed overflow on hostile input.
    U previous = 0;
    for (std::uint64_t i = 0; i < count; ++i) {
        switch ((codes[i / 4] >> (2 * (i % 4))) & 3) {
        case 0: previous += common; break;
        case 1: previous += take(Small{}); break;
        case 2: previous += take(Medium{}); break;
        default: previous += take(Large{}); break;
        }
        out[i] = previous;
    }
}

template <typename U>
std::vector<U> readCompressed(CrateCursor& at, std::uint64_t count, const char* what) {
    const std::uint64_t compressedSize = at.read<std::uint64_t>(what);
    std::string_view compressed = at.take(compressedSize, what);
    // Every integer takes at least its 2-bit code, so the count is bounded by what the
    // compressed bytes can expand to.
    if (count > lz4ExpansionBound(compressedSize) * 4)
        crateCorrupt(fmt::format("{}: {} integers cannot come from {} compressed bytes", what, count, compressedSize));
    std::vector<U> out(count);
    if (count == 0) return out;
    const std::uint64_t encodedMax = sizeof(U) + codesBytes(count) + count * sizeof(U);
    std::string encoded = decompressLz4(compressed, encodedMax, what);
    decode(encoded, out.data(), count, what);
    return out;
}

}  // namespace

std::uint64_t lz4ExpansionBound(std::uint64_t compressedBytes) { return compressedBytes * 256 + 64; }

std::string decompressLz4(std::string_view compressed, std::uint64_t maxOutput, const char* what) {
    if (compressed.empty()) crateCorrupt(fmt::format("{}: empty compressed data", what));
    maxOutput = std::min(maxOutput, lz4ExpansionBound(compressed.size()));
    std::string out;
    const unsigned chunks = static_cast<unsigned char>(compressed[0]);
    compressed.remove_prefix(1);
    if (chunks == 0) {
        out.reserve(maxOutput);
        decompressBlock(compressed, out, maxOutput, what);
        return out;
    }
    out.reserve(maxOutput);
    for (unsigned i = 0; i < chunks; ++i) {
        std::int32_t size = 0;
        if (compressed.size() < sizeof(size))
            crateCorrupt(fmt::format("{}: LZ4 chunk {} of {} is missing its size", what, i + 1, chunks));
        std::memcpy(&size, compressed.data(), sizeof(size));
        compressed.remove_prefix(sizeof(size));
        if (size < 0 || static_cast<std::uint64_t>(size) > compressed.size())
            crateCorrupt(fmt::format("{}: LZ4 chunk {} of {} claims {} bytes, {} remain", what, i + 1, chunks, size,
                                     compressed.size()));
        decompressBlock(compressed.substr(0, static_cast<std::size_t>(size)), out, maxOutput - out.size(), what);
        compressed.remove_prefix(static_cast<std::size_t>(size));
    }
    return out;
}

void decodeIntegers(std::string_view encoded, std::uint32_t* out, std::uint64_t count, const char* what) {
    decode(encoded, out, count, what);
}
void decodeIntegers(std::string_view encoded, std::uint64_t* out, std::uint64_t count, const char* what) {
    decode(encoded, out, count, what);
}

std::vector<std::uint32_t> readCompressedInts32(CrateCursor& at, std::uint64_t count, const char* what) {
    return readCompressed<std::uint32_t>(at, count, what);
}
std::vector<std::uint64_t> readCompressedInts64(CrateCursor& at, std::uint64_t count, const char* what) {
    return readCompressed<std::uint64_t>(at, count, what);
}

}  // namespace heliograph::usd
