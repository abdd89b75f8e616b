#include "tests/robustness/crate_surgery.h"

#include <lz4.h>

#include <stdexcept>

namespace heliograph::robustness {

CrateImage CrateImage::parse(std::string bytes) {
    CrateImage c;
    c.bytes = std::move(bytes);
    if (c.bytes.compare(0, 8, "PXR-USDC") != 0) throw std::runtime_error("not a crate file");
    c.tocOffset = c.get<std::int64_t>(16);
    const auto count = c.get<std::uint64_t>(c.tocOffset);
    for (std::uint64_t i = 0; i < count; ++i) {
        CrateSectionEntry s;
        s.tocEntry = c.tocOffset + 8 + 32 * i;
        s.name = std::string(c.bytes.data() + s.tocEntry, strnlen(c.bytes.data() + s.tocEntry, 16));
        s.start = c.get<std::int64_t>(s.tocEntry + 16);
        s.size = c.get<std::int64_t>(s.tocEntry + 24);
        c.sections.push_back(s);
    }
    return c;
}

CrateSectionEntry& CrateImage::section(std::string_view name) {
    for (auto& s : sections)
        if (s.name == name) return s;
    throw std::runtime_error("no section " + std::string(name));
}

void CrateImage::setSection(std::string_view name, std::int64_t start, std::int64_t size) {
    auto& s = section(name);
    s.start = start, s.size = size;
    put(s.tocEntry + 16, start);
    put(s.tocEntry + 24, size);
}

void CrateImage::renameSection(std::string_view name, const std::string& to) {
    auto& s = section(name);
    std::memset(bytes.data() + s.tocEntry, 0, 16);
    std::memcpy(bytes.data() + s.tocEntry, to.data(), std::min<std::size_t>(to.size(), 15));
    s.name = to;
}

std::uint64_t CrateImage::append(const std::string& more) {
    std::uint64_t at = bytes.size();
    bytes += more;
    return at;
}

void CrateImage::replaceSection(std::string_view name, const std::string& content) {
    const std::uint64_t at = append(content);
    setSection(name, static_cast<std::int64_t>(at), static_cast<std::int64_t>(content.size()));
}

std::string lz4Frame(std::string_view raw) {
    std::string out(1 + LZ4_compressBound(static_cast<int>(raw.size())), '\0');
    const int n = LZ4_compress_default(raw.data(), out.data() + 1, static_cast<int>(raw.size()),
                                       static_cast<int>(out.size() - 1));
    out.resize(1 + n);
    return out;
}

std::string codedInts(const std::vector<std::int32_t>& values) {
    std::string encoded = bytesOf(std::int32_t{0});  // the most common difference (never used)
    std::string codes((values.size() * 2 + 7) / 8, '\0');
    std::string diffs;
    std::int32_t previous = 0;
    for (std::size_t i = 0; i < values.size(); ++i) {
        codes[i / 4] = static_cast<char>(codes[i / 4] | (3 << (2 * (i % 4))));  // 32-bit difference
        diffs += bytesOf(static_cast<std::int32_t>(static_cast<std::uint32_t>(values[i]) - static_cast<std::uint32_t>(previous)));
        previous = values[i];
    }
    const std::string framed = lz4Frame(encoded + codes + diffs);
    return bytesOf(static_cast<std::uint64_t>(framed.size())) + framed;
}

std::uint64_t valueRep(int type, std::uint64_t payload, bool array, bool inlined, bool compressed) {
    return (array ? 1ull << 63 : 0) | (inlined ? 1ull << 62 : 0) | (compressed ? 1ull << 61 : 0) |
           (static_cast<std::uint64_t>(type) << 48) | (payload & ((1ull << 48) - 1));
}

CrateFields readFields(CrateImage& image) {
    CrateFields f;
    const auto& s = image.section("FIELDS");
    const auto count = image.get<std::uint64_t>(s.start);
    const auto tokensSize = image.get<std::uint64_t>(s.start + 8);
    f.tokenPart = image.bytes.substr(s.start, 16 + tokensSize);
    const std::size_t repsAt = s.start + 16 + tokensSize;
    const auto repsSize = image.get<std::uint64_t>(repsAt);
    f.reps.resize(count);
    const char* framed = image.bytes.data() + repsAt + 8;
    if (framed[0] != 0) throw std::runtime_error("FIELDS reps are not one LZ4 chunk");
    const int n = LZ4_decompress_safe(framed + 1, reinterpret_cast<char*>(f.reps.data()), static_cast<int>(repsSize - 1),
                                      static_cast<int>(count * 8));
    if (n != static_cast<int>(count * 8)) throw std::runtime_error("FIELDS reps did not decompress");
    return f;
}

std::vector<std::string> readTokens(CrateImage& image) {
    const auto& s = image.section("TOKENS");
    const auto count = image.get<std::uint64_t>(s.start);
    const auto size = image.get<std::uint64_t>(s.start + 8);
    const auto compressed = image.get<std::uint64_t>(s.start + 16);
    const char* framed = image.bytes.data() + s.start + 24;
    if (framed[0] != 0) throw std::runtime_error("TOKENS are not one LZ4 chunk");
    std::string chars(size, '\0');
    const int n = LZ4_decompress_safe(framed + 1, chars.data(), static_cast<int>(compressed - 1), static_cast<int>(size));
    if (n != static_cast<int>(size)) throw std::runtime_error("TOKENS did not decompress");
    std::vector<std::string> tokens;
    for (std::size_t p = 0; tokens.size() < count && p < chars.size(); p = chars.find('\0', p) + 1)
        tokens.emplace_back(chars.c_str() + p);
    return tokens;
}

void writeFields(CrateImage& image, const CrateFields& fields) {
    const std::string framed =
        lz4Frame(std::string_view(reinterpret_cast<const char*>(fields.reps.data()), fields.reps.size() * 8));
    image.replaceSection("FIELDS", fields.tokenPart + bytesOf(static_cast<std::uint64_t>(framed.size())) + framed);
}

}  // namespace heliograph::robustness
