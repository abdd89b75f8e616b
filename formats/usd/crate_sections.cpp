#include "formats/usd/crate_sections.h"

#include "formats/usd/crate_codec.h"
#include "formats/usd/crate_cursor.h"

#include <algorithm>
#include <map>

namespace heliograph::usd {

std::string CrateVersion::str() const { return fmt::format("{}.{}.{}", major, minor, patch); }

const std::string& CrateFile::token(std::uint32_t index) const {
    if (index >= tokens.size()) crateCorrupt(fmt::format("token index {} is out of range ({} tokens)", index, tokens.size()));
    return tokens[index];
}

const std::string& CrateFile::string(std::uint32_t index) const {
    if (index >= strings.size())
        crateCorrupt(fmt::format("string index {} is out of range ({} strings)", index, strings.size()));
    return token(strings[index]);
}

namespace {

constexpr std::uint64_t kBootstrapBytes = 88;  // ident[8], version[8], tocOffset, reserved[8]
constexpr CrateVersion v004{0, 4, 0};          // compressed structural sections
constexpr CrateVersion v001{0, 0, 1};          // padded Spec and path headers

struct Section {
    std::uint64_t start = 0, size = 0;
};

struct Bootstrap {
    CrateVersion version;
    std::uint64_t tocOffset = 0;
};

Bootstrap readBootstrap(std::string_view file) {
    if (file.size() < kBootstrapBytes)
        crateCorrupt(fmt::format("the file ({} bytes) is too small for the 88-byte crate bootstrap", file.size()));
    if (file.substr(0, 8) != "PXR-USDC") crateCorrupt("the bootstrap does not start with PXR-USDC");
    Bootstrap b;
    b.version = {static_cast<unsigned char>(file[8]), static_cast<unsigned char>(file[9]),
                 static_cast<unsigned char>(file[10])};
    // OU SdfFileVersion::CanRead: the same major version, and not newer than the software.
    if (b.version.major != kNewestCrateVersion.major || b.version > kNewestCrateVersion)
        throw CrateFormatError(fmt::format("version {} is newer than this reader knows (it reads up to {})",
                                           b.version.str(), kNewestCrateVersion.str()),
                               true);
    std::int64_t toc;
    std::memcpy(&toc, file.data() + 16, sizeof(toc));
    if (toc < static_cast<std::int64_t>(kBootstrapBytes) || static_cast<std::uint64_t>(toc) >= file.size())
        crateCorrupt(fmt::format("the table of contents offset {} is outside the file ({} bytes): truncated?", toc,
                                 file.size()));
    b.tocOffset = static_cast<std::uint64_t>(toc);
    return b;
}

std::map<std::string, Section> readToc(std::string_view file, std::uint64_t tocOffset) {
    CrateCursor at(file, tocOffset);
    std::uint64_t count = at.fits(at.read<std::uint64_t>("table of contents"), 32, "table of contents");
    std::map<std::string, Section> sections;
    for (std::uint64_t i = 0; i < count; ++i) {
        std::string_view name = at.take(16, "section name");
        name = name.substr(0, std::min<std::size_t>(name.find('\0'), 15));
        std::int64_t start = at.read<std::int64_t>("section start");
        std::int64_t size = at.read<std::int64_t>("section size");
        if (start < 0 || size < 0 || static_cast<std::uint64_t>(start) > file.size() ||
            static_cast<std::uint64_t>(size) > file.size() - static_cast<std::uint64_t>(start))
            crateCorrupt(fmt::format("section {} (bytes {} + {}) lies outside the file ({} bytes)", name, start, size,
                                     file.size()));
        // OU _TableOfContents::GetSection takes the first section of a name.
        sections.try_emplace(std::string(name), Section{static_cast<std::uint64_t>(start), static_cast<std::uint64_t>(size)});
    }
    return sections;
}

const Section& section(const std::map<std::string, Section>& toc, const char* name) {
    auto it = toc.find(name);
    if (it == toc.end()) crateCorrupt(fmt::format("the {} section is missing", name));
    return it->second;
}

void readTokens(CrateCursor at, CrateFile& f) {
    const std::uint64_t count = at.read<std::uint64_t>("TOKENS count");
    std::string chars;
    if (f.version < v004) {
        const std::uint64_t n = at.read<std::uint64_t>("TOKENS size");
        chars = std::string(at.take(n, "TOKENS"));
    } else {
        const std::uint64_t n = at.read<std::uint64_t>("TOKENS size");
        const std::uint64_t compressedSize = at.read<std::uint64_t>("TOKENS compressed size");
        std::string_view compressed = at.take(compressedSize, "TOKENS");
        if (n > lz4ExpansionBound(compressedSize))
            crateCorrupt(fmt::format("TOKENS: {} bytes cannot come from {} compressed bytes", n, compressedSize));
        chars = decompressLz4(compressed, n, "TOKENS");
        if (chars.size() != n)
            crateCorrupt(fmt::format("TOKENS: decompressed to {} bytes, the section says {}", chars.size(), n));
    }
    if (!chars.empty() && chars.back() != '\0') crateCorrupt("the TOKENS section is not null-terminated");
    if (count > chars.size()) crateCorrupt(fmt::format("TOKENS claims {} tokens in {} bytes", count, chars.size()));
    f.tokens.reserve(count);
    std::size_t p = 0;
    while (f.tokens.size() < count && p < chars.size()) {
        std::size_t end = chars.find('\0', p);
        f.tokens.emplace_back(chars, p, end - p);
        p = end + 1;
    }
    if (f.tokens.size() != count)
        crateCorrupt(fmt::format("TOKENS claims {} tokens, holds {}", count, f.tokens.size()));
}

void readStrings(CrateCursor at, CrateFile& f) {
    const std::uint64_t count = at.fits(at.read<std::uint64_t>("STRINGS count"), 4, "STRINGS");
    f.strings.resize(count);
    for (auto& s : f.strings) {
        s = at.read<std::uint32_t>("STRINGS");
        if (s >= f.tokens.size()) crateCorrupt(fmt::format("STRINGS names token {} of {}", s, f.tokens.size()));
    }
}

void readFields(CrateCursor at, CrateFile& f) {
    if (f.version < v004) {
        const std::uint64_t count = at.fits(at.read<std::uint64_t>("FIELDS count"), 16, "FIELDS");
        f.fields.resize(count);
        for (auto& field : f.fields) {
            at.read<std::uint32_t>("FIELDS");  // padding (OU Field::_unused_padding_)
            field.token = at.read<std::uint32_t>("FIELDS");
            field.rep = at.read<std::uint64_t>("FIELDS");
        }
    } else {
        const std::uint64_t count = at.read<std::uint64_t>("FIELDS count");
        std::vector<std::uint32_t> tokens = readCompressedInts32(at, count, "FIELDS tokens");
        const std::uint64_t repsSize = at.read<std::uint64_t>("FIELDS value size");
        std::string reps = decompressLz4(at.take(repsSize, "FIELDS values"), count * 8, "FIELDS values");
        if (reps.size() != count * 8)
            crateCorrupt(fmt::format("FIELDS: {} values decompressed to {} bytes", count, reps.size()));
        f.fields.resize(count);
        for (std::uint64_t i = 0; i < count; ++i) {
            f.fields[i].token = tokens[i];
            std::memcpy(&f.fields[i].rep, reps.data() + 8 * i, 8);
        }
    }
    for (const auto& field : f.fields)
        if (field.token >= f.tokens.size())
            crateCorrupt(fmt::format("FIELDS names token {} of {}", field.token, f.tokens.size()));
}

void readFieldSets(CrateCursor at, CrateFile& f) {
    if (f.version < v004) {
        const std::uint64_t count = at.fits(at.read<std::uint64_t>("FIELDSETS count"), 4, "FIELDSETS");
        f.fieldSets.resize(count);
        for (auto& i : f.fieldSets) i = at.read<std::uint32_t>("FIELDSETS");
    } else {
        const std::uint64_t count = at.read<std::uint64_t>("FIELDSETS count");
        f.fieldSets = readCompressedInts32(at, count, "FIELDSETS");
    }
    // OU _ReadFieldSets: runs must be terminated; OU _ReadStructuralSections: indices in range.
    if (!f.fieldSets.empty() && f.fieldSets.back() != kFieldSetEnd) crateCorrupt("FIELDSETS is not terminated");
    for (std::uint32_t i : f.fieldSets)
        if (i != kFieldSetEnd && i >= f.fields.size())
            crateCorrupt(fmt::format("FIELDSETS names field {} of {}", i, f.fields.size()));
}

void readSpecs(CrateCursor at, CrateFile& f) {
    if (f.version < v004) {
        const std::uint64_t bytes = f.version == v001 ? 16 : 12;
        const std::uint64_t count = at.fits(at.read<std::uint64_t>("SPECS count"), bytes, "SPECS");
        f.specs.resize(count);
        for (auto& s : f.specs) {
            if (f.version == v001) at.read<std::uint32_t>("SPECS");  // padding (OU Spec_0_0_1)
            s.path = at.read<std::uint32_t>("SPECS");
            s.fieldSet = at.read<std::uint32_t>("SPECS");
            s.type = static_cast<CrateSpecType>(at.read<std::uint32_t>("SPECS"));
        }
    } else {
        const std::uint64_t count = at.read<std::uint64_t>("SPECS count");
        std::vector<std::uint32_t> paths = readCompressedInts32(at, count, "SPECS paths");
        std::vector<std::uint32_t> sets = readCompressedInts32(at, count, "SPECS field sets");
        std::vector<std::uint32_t> types = readCompressedInts32(at, count, "SPECS types");
        f.specs.resize(count);
        for (std::uint64_t i = 0; i < count; ++i)
            f.specs[i] = {paths[i], sets[i], static_cast<CrateSpecType>(types[i])};
    }
    // OU _ReadStructuralSections' sanity checks.
    for (const auto& s : f.specs) {
        if (s.path >= f.paths.size()) crateCorrupt(fmt::format("SPECS names path {} of {}", s.path, f.paths.size()));
        if (s.fieldSet >= f.fieldSets.size() || (s.fieldSet && f.fieldSets[s.fieldSet - 1] != kFieldSetEnd))
            crateCorrupt(fmt::format("SPECS names field set {}, which does not start a run", s.fieldSet));
        const auto t = static_cast<std::uint32_t>(s.type);
        if (t == 0 || t > static_cast<std::uint32_t>(CrateSpecType::VariantSet))
            crateCorrupt(fmt::format("spec <{}> has invalid spec type {}", f.paths[s.path].path.str(), t));
    }
}

}  // namespace

CrateFile readCrateSections(SharedBytes bytes, std::string identifier) {
    CrateFile f;
    const std::string_view file = bytes.data;
    const Bootstrap boot = readBootstrap(file);
    f.version = boot.version;
    f.data = std::make_shared<const CrateData>(CrateData{std::move(identifier), std::move(bytes), boot.version});
    const auto toc = readToc(file, boot.tocOffset);
    readTokens(CrateCursor(file, section(toc, "TOKENS").start), f);
    readStrings(CrateCursor(file, section(toc, "STRINGS").start), f);
    readFields(CrateCursor(file, section(toc, "FIELDS").start), f);
    readFieldSets(CrateCursor(file, section(toc, "FIELDSETS").start), f);
    const Section& paths = section(toc, "PATHS");
    CrateCursor at(file, paths.start);
    readCratePaths(at, paths.start + paths.size, f);
    readSpecs(CrateCursor(file, section(toc, "SPECS").start), f);
    return f;
}

}  // namespace heliograph::usd
