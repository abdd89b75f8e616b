// USDZ packages: an uncompressed zip whose members start on 64-byte boundaries. Only stored
// members are read; the package is memory-mapped and members are views into it.
#pragma once

#include "formats/usd/shared_bytes.h"

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace heliograph::usd {

struct ZipMember {
    std::string name;
    std::uint64_t dataOffset = 0;
    std::uint64_t size = 0;
};

class UsdzPackage {
public:
    // Maps and indexes `path`. Throws InputError when it is not a readable stored zip.
    static std::shared_ptr<const UsdzPackage> open(const std::string& path);
    // Indexes zip bytes already in memory (`path` is only used in diagnostics).
    static std::shared_ptr<const UsdzPackage> fromBytes(std::string bytes, const std::string& path);

    const std::vector<ZipMember>& members() const { return members_; }  // in archive order
    const ZipMember* find(std::string_view name) const;
    std::string_view bytes(const ZipMember& m) const { return data_.data.substr(m.dataOffset, m.size); }
    // The member's bytes, keeping the package's storage alive.
    SharedBytes shared(const ZipMember& m) const { return data_.slice(m.dataOffset, m.size); }
    const std::string& path() const { return path_; }

private:
    static std::shared_ptr<const UsdzPackage> index(SharedBytes bytes, const std::string& path);

    std::string path_;
    SharedBytes data_;
    std::vector<ZipMember> members_;
};

}  // namespace heliograph::usd
