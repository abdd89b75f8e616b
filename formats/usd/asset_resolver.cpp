#include "formats/usd/asset_resolver.h"

#include "pipeline/core/error.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace heliograph::usd {

std::string outsideRootMessage(const std::string& authored, const std::string& resolved, const std::string& root) {
    return fmt::format("asset path @{}@ resolves to {}, outside the asset root {} (--asset-root DIR widens the root; "
                       "--allow-outside-root reads it anyway)",
                       authored, fs::absolute(resolved).lexically_normal().string(), root);
}

bool splitPackagePath(const std::string& id, std::string& package, std::string& member) {
    if (id.empty() || id.back() != ']') return false;
    auto open = id.find('[');
    if (open == std::string::npos) return false;
    package = id.substr(0, open);
    member = id.substr(open + 1, id.size() - open - 2);
    return true;
}

std::string AssetResolver::resolve(const std::string& authored, const std::string& anchor) const {
    if (authored.empty()) return {};
    std::string pkg, member;
    if (splitPackagePath(authored, pkg, member)) {
        return resolve(pkg, anchor) + "[" + member + "]";
    }
    if (splitPackagePath(anchor, pkg, member)) {
        if (fs::path(authored).is_absolute()) return fs::path(authored).lexically_normal().string();
        fs::path inner = (fs::path(member).parent_path() / authored).lexically_normal();
        std::string s = inner.generic_string();
        // A path that climbs out of the package leaves it, relative to the package file.
        if (s.rfind("../", 0) == 0) return (fs::path(pkg).parent_path() / s).lexically_normal().string();
        return pkg + "[" + s + "]";
    }
    fs::path p(authored);
    if (p.is_absolute()) return p.lexically_normal().string();
    fs::path base = fs::path(anchor).parent_path();
    return (base / p).lexically_normal().string();
}

void AssetResolver::setRoots(const std::vector<std::string>& directories, bool allowOutside) {
    roots_.clear();
    for (const auto& d : directories)
        if (!d.empty()) roots_.push_back(fs::absolute(d).lexically_normal().string());
    allowOutside_ = allowOutside || roots_.empty();
}

std::string AssetResolver::root() const {
    std::string s;
    for (const auto& r : roots_) s += (s.empty() ? "" : ", ") + r;
    return s;
}

bool AssetResolver::withinRoot(const std::string& resolved) const {
    if (allowOutside_) return true;
    std::string pkg, member;
    fs::path file = splitPackagePath(resolved, pkg, member) ? fs::path(pkg) : fs::path(resolved);
    file = fs::absolute(file).lexically_normal();
    for (const auto& root : roots_) {
        fs::path rel = file.lexically_relative(root);
        if (!rel.empty() && *rel.begin() != "..") return true;
    }
    return false;
}

const std::string* AssetResolver::memoryAsset(const std::string& path) const {
    auto it = memory_->find(path);
    return it == memory_->end() ? nullptr : &it->second;
}

bool AssetResolver::isFile(const std::string& path) const {
    if (memory_) return memoryAsset(path) != nullptr;
    std::error_code ec;
    return fs::is_regular_file(path, ec);
}

std::shared_ptr<const UsdzPackage> AssetResolver::package(const std::string& path) {
    auto it = packages_.find(path);
    if (it != packages_.end()) return it->second;
    std::shared_ptr<const UsdzPackage> pkg;
    if (!memory_) pkg = UsdzPackage::open(path);
    else if (const std::string* bytes = memoryAsset(path)) pkg = UsdzPackage::fromBytes(*bytes, path);
    else throw InputError(path, "cannot open USDZ package: file not found");
    packages_[path] = pkg;
    return pkg;
}

bool AssetResolver::exists(const std::string& resolved) {
    std::string pkg, member;
    if (splitPackagePath(resolved, pkg, member)) {
        if (!isFile(pkg)) return false;
        return package(pkg)->find(member) != nullptr;
    }
    return isFile(resolved);
}

std::optional<SharedBytes> AssetResolver::bytes(const std::string& resolved) {
    std::string pkg, member;
    if (splitPackagePath(resolved, pkg, member)) {
        if (!isFile(pkg)) return std::nullopt;
        auto p = package(pkg);
        const ZipMember* m = p->find(member);
        if (!m) return std::nullopt;
        return p->shared(*m);
    }
    if (!isFile(resolved)) return std::nullopt;
    if (memory_) return SharedBytes{*memoryAsset(resolved), memory_};  // no copy: the map outlives the view
    return mapFile(resolved);
}

std::optional<std::string> AssetResolver::read(const std::string& resolved) {
    std::string pkg, member;
    if (splitPackagePath(resolved, pkg, member)) {
        if (!isFile(pkg)) return std::nullopt;
        auto p = package(pkg);
        const ZipMember* m = p->find(member);
        if (!m) return std::nullopt;
        return std::string(p->bytes(*m));
    }
    if (memory_) {
        const std::string* bytes = memoryAsset(resolved);
        return bytes ? std::optional<std::string>(*bytes) : std::nullopt;
    }
    std::ifstream in(resolved, std::ios::binary);
    if (!in) return std::nullopt;
    std::error_code ec;
    if (!fs::is_regular_file(resolved, ec)) return std::nullopt;
    std::string data;
    in.seekg(0, std::ios::end);
    data.resize(static_cast<std::size_t>(in.tellg()));
    in.seekg(0);
    in.read(data.data(), static_cast<std::streamsize>(data.size()));
    return data;
}

}  // namespace heliograph::usd
