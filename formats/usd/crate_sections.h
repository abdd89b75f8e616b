// The structural part of a crate (usdc) file, as OU pxr/usd/sdf/crateFile.cpp lays it out: an
// 88-byte bootstrap ("PXR-USDC", version, offset of the table of contents), the table of contents
// (named sections), and the six sections every layer needs: TOKENS, STRINGS, FIELDS, FIELDSETS,
// PATHS and SPECS. Values stay in the file; fields hold their 64-bit ValueReps (crate_values.h).
#pragma once

#include "formats/usd/shared_bytes.h"
#include "formats/usd/value.h"

#include <cstdint>
#include <string>
#include <vector>

namespace heliograph::usd {

struct CrateVersion {
    int major = 0, minor = 0, patch = 0;
    auto operator<=>(const CrateVersion&) const = default;
    std::string str() const;
};

// The newest crate version this reader knows (0.11.0 added relocates; 0.12.0 splines, 0.14.0
// array edits, which the layer model cannot hold). Newer files are refused, as OpenUSD refuses a
// file newer than its software version.
constexpr CrateVersion kNewestCrateVersion{0, 11, 0};

struct CrateField {
    std::uint32_t token = 0;  // field name, an index into tokens
    std::uint64_t rep = 0;    // the ValueRep
};

// SdfSpecType as crate stores it.
enum class CrateSpecType : std::uint32_t {
    Unknown = 0, Attribute, Connection, Expression, Mapper, MapperArg, Prim, PseudoRoot, Relationship,
    RelationshipTarget, Variant, VariantSet
};

struct CrateSpec {
    std::uint32_t path = 0;      // index into paths
    std::uint32_t fieldSet = 0;  // index of the first field in fieldSets
    CrateSpecType type = CrateSpecType::Unknown;
};

// A path of the PATHS section. Paths through relationship targets or connections ("/A.rel[/B]")
// are kept as text but not `usable`: the layer model has no specs there.
struct CratePath {
    SdfPath path;
    bool usable = true;
};

constexpr std::uint32_t kFieldSetEnd = ~0u;  // ends each run of field indices in fieldSets

// The file's bytes and what decoding a value needs besides the tables; shared with the arrays
// that are decoded on first use, so they outlive the reader.
struct CrateData {
    std::string identifier;  // names the file in errors
    SharedBytes bytes;
    CrateVersion version;
};

struct CrateFile {
    std::shared_ptr<const CrateData> data;
    CrateVersion version;  // data->version
    std::vector<std::string> tokens;
    std::vector<std::uint32_t> strings;  // token indices
    std::vector<CrateField> fields;
    std::vector<std::uint32_t> fieldSets;
    std::vector<CratePath> paths;
    std::vector<CrateSpec> specs;

    const std::string& string(std::uint32_t index) const;  // throws CrateFormatError when out of range
    const std::string& token(std::uint32_t index) const;
};

// Reads the bootstrap, the table of contents and the structural sections, checking every index
// they hold. Throws CrateFormatError.
CrateFile readCrateSections(SharedBytes bytes, std::string identifier);

// The PATHS section at the cursor (after its path count) into `file.paths` (crate_paths.cpp).
class CrateCursor;
void readCratePaths(CrateCursor& at, std::uint64_t sectionEnd, CrateFile& file);

}  // namespace heliograph::usd
