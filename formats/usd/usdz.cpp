#include "formats/usd/usdz.h"

#include "pipeline/core/error.h"

#include <fmt/format.h>

#include <algorithm>

namespace heliograph::usd {

namespace {
std::uint32_t le16(std::string_view d, std::size_t at) {
    return static_cast<unsigned char>(d[at]) | (static_cast<unsigned char>(d[at + 1]) << 8);
}
std::uint32_t le32(std::string_view d, std::size_t at) {
    return le16(d, at) | (le16(d, at + 2) << 16);
}
}  // namespace

std::shared_ptr<const UsdzPackage> UsdzPackage::open(const std::string& path) {
    return index(mapFile(path), path);
}

std::shared_ptr<const UsdzPackage> UsdzPackage::fromBytes(std::string bytes, const std::string& path) {
    return index(ownBytes(std::move(bytes)), path);
}

std::shared_ptr<const UsdzPackage> UsdzPackage::index(SharedBytes bytes, const std::string& path) {
    auto pkg = std::make_shared<UsdzPackage>();
    pkg->path_ = path;
    pkg->data_ = std::move(bytes);
    const std::string_view d = pkg->data_.data;
    auto bad = [&](const std::string& why) { throw InputError(path, "invalid USDZ package: " + why); };
    if (d.size() < 22) bad("too small for a zip archive");
    // The end-of-central-directory record sits in the last 64 KiB (22 bytes + comment).
    std::size_t eocd = std::string::npos;
    std::size_t lowest = d.size() > 22 + 65535 ? d.size() - 22 - 65535 : 0;
    for (std::size_t i = d.size() - 22 + 1; i-- > lowest;) {
        if (le32(d, i) == 0x06054b50) { eocd = i; break; }
    }
    if (eocd == std::string::npos) bad("no end of central directory record");
    std::uint32_t count = le16(d, eocd + 10);
    std::uint64_t cdOffset = le32(d, eocd + 16);
    if (cdOffset == 0xffffffffu || count == 0xffff) bad("zip64 archives are not supported");
    std::size_t p = cdOffset;
    for (std::uint32_t i = 0; i < count; ++i) {
        if (p + 46 > d.size() || le32(d, p) != 0x02014b50) bad("corrupt central directory");
        std::uint32_t method = le16(d, p + 10);
        std::uint64_t csize = le32(d, p + 20), usize = le32(d, p + 24);
        std::uint32_t nameLen = le16(d, p + 28), extraLen = le16(d, p + 30), commentLen = le16(d, p + 32);
        std::uint64_t local = le32(d, p + 42);
        if (p + 46 + nameLen > d.size()) bad("corrupt central directory");
        std::string name(d.substr(p + 46, nameLen));
        p += 46 + nameLen + extraLen + commentLen;
        if (name.empty() || name.back() == '/') continue;  // directory entries
        if (method != 0) bad(fmt::format("member '{}' is compressed (USDZ requires stored members)", name));
        if (csize != usize) bad(fmt::format("member '{}' has mismatched sizes", name));
        if (local + 30 > d.size() || le32(d, local) != 0x04034b50) bad(fmt::format("member '{}' has no local header", name));
        std::uint64_t dataOffset = local + 30 + le16(d, local + 26) + le16(d, local + 28);
        if (dataOffset + usize > d.size()) bad(fmt::format("member '{}' runs past the end of the file", name));
        // Names are stored as find() looks them up: without a leading "./" (a member indexed as
        // "./a.usda" could otherwise never be found; the fuzzer's invariant caught it).
        while (name.substr(0, 2) == "./") name.erase(0, 2);
        pkg->members_.push_back({name, dataOffset, usize});
    }
    // "The first file" means first in the archive, which is the lowest data offset.
    std::stable_sort(pkg->members_.begin(), pkg->members_.end(),
                     [](const ZipMember& a, const ZipMember& b) { return a.dataOffset < b.dataOffset; });
    if (pkg->members_.empty()) bad("the archive is empty");
    return pkg;
}

const ZipMember* UsdzPackage::find(std::string_view name) const {
    while (name.substr(0, 2) == "./") name.remove_prefix(2);
    for (const auto& m : members_)
        if (m.name == name) return &m;
    return nullptr;
}

}  // namespace heliograph::usd
