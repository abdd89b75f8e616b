#include "pipeline/engine/artifact_cache.h"

#include "pipeline/core/atomic_file.h"
#include "pipeline/core/hash.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace heliograph::engine {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kManifest = "manifest.json";
constexpr const char* kFormat = "heliograph-artifact 1";

std::vector<std::uint8_t> readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + p.string());
    in.seekg(0, std::ios::end);
    std::vector<std::uint8_t> bytes(std::size_t(in.tellg()));
    in.seekg(0);
    in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(bytes.size()));
    if (!in) throw std::runtime_error("cannot read " + p.string());
    return bytes;
}

bool validKey(const std::string& key) {
    return key.size() >= 8 && std::all_of(key.begin(), key.end(), [](char c) {
               return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
           });
}

// This host's name as a temp name may carry it: no dots (the name's field separator), no slashes.
std::string hostTag() {
    char name[256] = {};
    if (::gethostname(name, sizeof name - 1) != 0 || !name[0]) return "localhost";
    std::string h = name;
    for (char& c : h)
        if (c == '.' || c == '/' || c == '@') c = '-';
    return h;
}

// <pid>@<host>.<n>.<rand>: a temp directory says which process on which host writes it, so that
// a process on another host sharing the cache never judges it by a pid that is not its own.
std::string uniqueSuffix() {
    static std::atomic<std::uint64_t> counter{0};
    static const std::string host = hostTag();
    std::random_device rd;
    return fmt::format("{}@{}.{}.{:08x}", ::getpid(), host, counter++, rd());
}

void touch(const fs::path& p) {
    // LRU clock for gc: the manifest's mtime is "last used".
    ::utimensat(AT_FDCWD, p.c_str(), nullptr, 0);
}

json parseManifest(const std::string& key, const fs::path& file) {
    std::vector<std::uint8_t> bytes;
    try {
        bytes = readAll(file);
    } catch (const std::exception& e) {
        throw CorruptEntry(key, e.what());
    }
    json m = json::parse(bytes.begin(), bytes.end(), nullptr, false);
    if (m.is_discarded() || !m.is_object() || m.value("format", "") != kFormat || m.value("key", "") != key ||
        !m.contains("files") || !m["files"].is_object())
        throw CorruptEntry(key, "manifest.json is unreadable or does not describe this key");
    return m;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

ArtifactReader::ArtifactReader(std::string key, fs::path dir, json manifest)
    : key_(std::move(key)), dir_(std::move(dir)), manifest_(std::move(manifest)) {}

bool ArtifactReader::has(const std::string& name) const { return manifest_["files"].contains(name); }

std::vector<std::string> ArtifactReader::files() const {
    std::vector<std::string> out;
    for (auto& [name, _] : manifest_["files"].items()) out.push_back(name);
    std::sort(out.begin(), out.end());
    return out;
}

std::string ArtifactReader::fileHash(const std::string& name) const {
    if (!has(name)) throw CorruptEntry(key_, "no file " + name);
    return manifest_["files"][name].value("xxh3", "");
}

std::vector<std::uint8_t> ArtifactReader::read(const std::string& name) const {
    if (!has(name)) throw CorruptEntry(key_, "no file " + name + " in the manifest");
    std::vector<std::uint8_t> bytes;
    try {
        bytes = readAll(dir_ / name);
    } catch (const std::exception& e) {
        throw CorruptEntry(key_, e.what());
    }
    const json& f = manifest_["files"][name];
    if (bytes.size() != f.value("bytes", std::uint64_t(0)) || hashBytes(bytes) != f.value("xxh3", ""))
        throw CorruptEntry(key_, name + " does not match its hash in the manifest");
    return bytes;
}

std::string ArtifactReader::readText(const std::string& name) const {
    auto b = read(name);
    return std::string(b.begin(), b.end());
}

// ---------------------------------------------------------------------------------------------

ArtifactWriter::~ArtifactWriter() {
    if (!committed_) {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
}

void ArtifactWriter::write(const std::string& name, std::span<const std::uint8_t> bytes) {
    if (name.empty() || name == kManifest || name.find("..") != std::string::npos)
        throw std::invalid_argument("bad artifact file name '" + name + "'");
    fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    writeFileAtomic(p, bytes);
    files_[name] = {{"bytes", bytes.size()}, {"xxh3", hashBytes(bytes)}};
}

void ArtifactWriter::write(const std::string& name, const std::string& text) {
    write(name, std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

void ArtifactWriter::adopt(const std::string& name) {
    fs::path p = dir_ / name;
    auto bytes = readAll(p);
    syncPath(p);
    files_[name] = {{"bytes", bytes.size()}, {"xxh3", hashBytes(bytes)}};
}

// ---------------------------------------------------------------------------------------------

ArtifactCache::ArtifactCache(fs::path root) : root_(std::move(root)) {
    fs::create_directories(root_ / "objects");
    fs::create_directories(root_ / "tmp");
    fs::create_directories(root_ / "locks");
}

fs::path ArtifactCache::entryDir(const std::string& key) const {
    if (!validKey(key)) throw std::invalid_argument("bad cache key '" + key + "'");
    return root_ / "objects" / key.substr(0, 2) / key;
}

fs::path ArtifactCache::lockFile(const std::string& key) const { return root_ / "locks" / (key + ".lock"); }

bool ArtifactCache::contains(const std::string& key) const {
    std::error_code ec;
    return fs::is_regular_file(entryDir(key) / kManifest, ec);
}

std::optional<ArtifactReader> ArtifactCache::open(const std::string& key) const {
    fs::path dir = entryDir(key);
    std::error_code ec;
    if (!fs::exists(dir / kManifest, ec)) {
        if (fs::exists(dir, ec)) throw CorruptEntry(key, "manifest.json is missing");
        return std::nullopt;
    }
    json m = parseManifest(key, dir / kManifest);
    for (auto& [name, f] : m["files"].items()) {
        auto size = fs::file_size(dir / name, ec);
        if (ec || size != f.value("bytes", std::uint64_t(0)))
            throw CorruptEntry(key, name + (ec ? " is missing" : " has the wrong size"));
    }
    touch(dir / kManifest);
    return ArtifactReader(key, dir, std::move(m));
}

std::unique_ptr<ArtifactWriter> ArtifactCache::create(const std::string& key) const {
    std::unique_ptr<ArtifactWriter> w(new ArtifactWriter());
    w->key_ = key;
    w->root_ = root_;
    w->dir_ = root_ / "tmp" / (key + "." + uniqueSuffix());
    fs::create_directories(w->dir_);
    return w;
}

void ArtifactCache::commit(ArtifactWriter& w, const json& info) const {
    json m = info;
    m["format"] = kFormat;
    m["key"] = w.key_;
    m["files"] = w.files_;
    m["created"] = std::chrono::duration_cast<std::chrono::seconds>(
                       std::chrono::system_clock::now().time_since_epoch()).count();
    writeFileAtomic(w.dir_ / kManifest, m.dump(1) + "\n");
    syncPath(w.dir_);
    fs::path dest = entryDir(w.key_);
    fs::create_directories(dest.parent_path());
    std::error_code ec;
    if (fs::exists(dest, ec)) {
        // A damaged entry (or an identical one from a process that ignored the lock): move the
        // old one aside first; rename cannot replace a non-empty directory.
        fs::path trash = root_ / "tmp" / (w.key_ + ".old." + uniqueSuffix());
        fs::rename(dest, trash, ec);
        fs::remove_all(trash, ec);
    }
    fs::rename(w.dir_, dest);
    w.committed_ = true;
    syncPath(dest.parent_path());
}

void ArtifactCache::discard(const std::string& key) const {
    fs::path dir = entryDir(key);
    fs::path trash = root_ / "tmp" / (key + ".corrupt." + uniqueSuffix());
    std::error_code ec;
    fs::rename(dir, trash, ec);
    if (!ec) fs::remove_all(trash, ec);
    else fs::remove_all(dir, ec);
}

FileLock ArtifactCache::lock(const std::string& key) const {
    return FileLock::acquire(lockFile(key), FileLock::Mode::Exclusive);
}
FileLock ArtifactCache::lockShared(const std::string& key) const {
    return FileLock::acquire(lockFile(key), FileLock::Mode::Shared);
}

std::vector<CacheEntryInfo> ArtifactCache::entries() const {
    std::vector<CacheEntryInfo> out;
    std::error_code ec;
    for (const auto& shard : fs::directory_iterator(root_ / "objects", ec)) {
        if (!shard.is_directory()) continue;
        for (const auto& e : fs::directory_iterator(shard.path(), ec)) {
            if (!e.is_directory()) continue;
            CacheEntryInfo info;
            info.key = e.path().filename().string();
            info.dir = e.path();
            struct stat st {};
            if (::stat((e.path() / kManifest).c_str(), &st) == 0)
                info.lastUsedNs = std::int64_t(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
            for (const auto& f : fs::recursive_directory_iterator(e.path(), ec))
                if (f.is_regular_file()) info.bytes += f.file_size(ec);
            try {
                json m = parseManifest(info.key, e.path() / kManifest);
                info.stage = m.value("stage", "");
            } catch (const CorruptEntry&) {
                info.stage = "?";
            }
            out.push_back(std::move(info));
        }
    }
    std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.key < b.key; });
    return out;
}

VerifyFinding ArtifactCache::verifyEntry(const std::string& key) const {
    VerifyFinding f{key, "", ""};
    try {
        auto r = open(key);
        if (!r) {
            f.problem = "absent";
            return f;
        }
        f.stage = r->manifest().value("stage", "");
        for (const auto& name : r->files()) (void)r->read(name);
    } catch (const CorruptEntry& e) {
        f.problem = e.what();
    }
    return f;
}

std::vector<VerifyFinding> ArtifactCache::verify() const {
    std::vector<VerifyFinding> out;
    for (const auto& e : entries()) {
        FileLock l = lockShared(e.key);  // never judge an entry a writer is replacing
        out.push_back(verifyEntry(e.key));
    }
    return out;
}

std::vector<CacheEntryInfo> ArtifactCache::gc(std::uint64_t maxBytes) const {
    cleanStaleTemps();
    std::vector<CacheEntryInfo> all = entries(), evicted;
    std::uint64_t total = 0;
    for (const auto& e : all) total += e.bytes;
    std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.lastUsedNs < b.lastUsedNs; });
    for (const auto& e : all) {
        if (total <= maxBytes) break;
        FileLock l = FileLock::tryAcquire(lockFile(e.key), FileLock::Mode::Exclusive);
        if (!l.locked()) continue;  // in use by a running process
        discard(e.key);
        total -= e.bytes;
        evicted.push_back(e);
    }
    return evicted;
}

void ArtifactCache::cleanStaleTemps() const {
    // A writer on this host is alive while its pid is; one on another host (a shared cache) cannot
    // be asked, so its temp directory is left until it is older than any build runs (a host that
    // died mid-write). Nothing in tmp/ is ever read as an entry either way.
    constexpr auto kOtherHostAge = std::chrono::hours(24);
    static const std::string host = hostTag();
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(root_ / "tmp", ec)) {
        // Names are <key>.<pid>[@<host>].<n>.<rand> or <key>.old|corrupt.<pid>[@<host>]...
        std::string name = e.path().filename().string();
        std::vector<std::string> parts;
        std::size_t start = 0;
        for (std::size_t dot; (dot = name.find('.', start)) != std::string::npos; start = dot + 1)
            parts.push_back(name.substr(start, dot - start));
        parts.push_back(name.substr(start));
        std::size_t pidField = (parts.size() > 1 && (parts[1] == "old" || parts[1] == "corrupt")) ? 2 : 1;
        if (parts.size() <= pidField) continue;
        const std::string& owner = parts[pidField];
        const std::size_t at = owner.find('@');
        if (at != std::string::npos && owner.substr(at + 1) != host) {
            std::error_code tec;
            auto written = fs::last_write_time(e.path(), tec);
            if (!tec && fs::file_time_type::clock::now() - written > kOtherHostAge) fs::remove_all(e.path(), ec);
            continue;
        }
        long pid = std::strtol(owner.c_str(), nullptr, 10);
        if (pid <= 0) continue;
        if (pid == ::getpid()) continue;
        if (::kill(pid_t(pid), 0) == 0 || errno == EPERM) continue;  // its writer is alive
        fs::remove_all(e.path(), ec);
    }
}

std::uint64_t parseByteSize(const std::string& text) {
    if (text.empty()) throw std::invalid_argument("empty size");
    std::size_t used = 0;
    double v = std::stod(text, &used);
    std::string unit = text.substr(used);
    std::transform(unit.begin(), unit.end(), unit.begin(), [](unsigned char c) { return std::toupper(c); });
    if (!unit.empty() && unit.back() == 'B') unit.pop_back();
    if (!unit.empty() && unit.back() == 'I') unit.pop_back();
    double mul = 1;
    if (unit == "") mul = 1;
    else if (unit == "K") mul = 1024.0;
    else if (unit == "M") mul = 1024.0 * 1024;
    else if (unit == "G") mul = 1024.0 * 1024 * 1024;
    else if (unit == "T") mul = 1024.0 * 1024 * 1024 * 1024;
    else throw std::invalid_argument("unknown size unit in '" + text + "' (use K, M, G or T)");
    if (!(v >= 0)) throw std::invalid_argument("size must be non-negative: '" + text + "'");
    return std::uint64_t(v * mul);
}

fs::path defaultCacheDir() {
    if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return fs::path(x) / "heliograph";
    if (const char* h = std::getenv("HOME"); h && *h) return fs::path(h) / ".cache" / "heliograph";
    return fs::temp_directory_path() / "heliograph-cache";
}

}  // namespace heliograph::engine
