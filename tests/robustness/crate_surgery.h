// Editing real crate (usdc) files into bad ones: the table of contents parsed, sections cut,
// moved, renamed or replaced by new content appended at the end, value reps rewritten, and the
// two encodings the format uses (LZ4 in TfFastCompression's framing, crate's integer coding)
// written so replacement sections are well-formed except for the one fault each test wants.
// liblz4 compresses; the integer coding is written in its plainest legal form.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

namespace heliograph::robustness {

struct CrateSectionEntry {
    std::string name;
    std::size_t tocEntry = 0;  // byte offset of this entry in the table of contents
    std::int64_t start = 0, size = 0;
};

struct CrateImage {
    std::string bytes;
    std::int64_t tocOffset = 0;
    std::vector<CrateSectionEntry> sections;

    static CrateImage parse(std::string bytes);  // the bytes of a well-formed crate file

    CrateSectionEntry& section(std::string_view name);
    std::string_view content(std::string_view name) { auto& s = section(name); return std::string_view(bytes).substr(s.start, s.size); }
    void setSection(std::string_view name, std::int64_t start, std::int64_t size);
    void renameSection(std::string_view name, const std::string& to);
    // Appends `content` after everything and points section `name` at it.
    void replaceSection(std::string_view name, const std::string& content);
    // Appends `bytes` and returns their offset (for values that reps then point at).
    std::uint64_t append(const std::string& more);

    template <typename T>
    void put(std::size_t at, T v) { std::memcpy(bytes.data() + at, &v, sizeof(T)); }
    template <typename T>
    T get(std::size_t at) const { T v; std::memcpy(&v, bytes.data() + at, sizeof(T)); return v; }
};

// TfFastCompression of `raw`: one chunk (a zero byte, then an LZ4 block).
std::string lz4Frame(std::string_view raw);
// LZ4-framed integer coding of `values` (most common value 0, every difference as 32 bits),
// preceded by its uint64 size, as the structural sections store it.
std::string codedInts(const std::vector<std::int32_t>& values);

template <typename T>
std::string bytesOf(T v) { return std::string(reinterpret_cast<const char*>(&v), sizeof(T)); }

// A 64-bit ValueRep.
std::uint64_t valueRep(int type, std::uint64_t payload, bool array = false, bool inlined = false, bool compressed = false);

// Crate 0.8's FIELDS section: the value reps decompressed, edited by `edit`, recompressed.
struct CrateFields {
    std::vector<std::uint64_t> reps;
    std::string tokenPart;  // the field-name tokens, kept as they were
};
CrateFields readFields(CrateImage& image);
void writeFields(CrateImage& image, const CrateFields& fields);

// Crate 0.8's TOKENS, decompressed.
std::vector<std::string> readTokens(CrateImage& image);

}  // namespace heliograph::robustness
