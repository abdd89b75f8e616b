// USDZ packages: an uncompressed zip whose members start on 64-byte boundaries. Only stored
// members are read; the package is held in memory and members are views into it.
#pragma once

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
    // Reads and indexes `path`. Throws InputError when it is not a readable stored zip.
    static std::shared_ptr<const UsdzPackage> open(const std::string& path);
    // Indexes zip bytes already in memory (`path` is only used in diagnostics).
    static std::shared_ptr<const UsdzPackage> fromBytes(std::string bytes, const std::string& path);

    const std::vector<ZipMember>& members() const { return members_; }  // in archive order
    const ZipMember* find(std::string_view name) const;
    std::string_view bytes(const ZipMember& m) const {
        return std::string_view(data_).substr(m.dataOffset, m.size);
    }
    const std::string& path() const { return path_; }

private:
    std::string path_;
    std::string data_;
    std::vector<ZipMember> members_;
};

}  // namespace heliograph::usd
