#include "pipeline/engine/file_index.h"

#include "pipeline/core/atomic_file.h"
#include "pipeline/core/error.h"
#include "pipeline/core/hash.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sys/stat.h>

namespace heliograph::engine {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
constexpr int kIndexVersion = 1;
std::string normal(const fs::path& p) { return fs::absolute(p).lexically_normal().string(); }
}  // namespace

FileStat statFile(const fs::path& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) throw InputError(path.string(), std::strerror(errno));
    FileStat s;
    s.size = std::uint64_t(st.st_size);
    s.mtimeNs = std::int64_t(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
    s.ctimeNs = std::int64_t(st.st_ctim.tv_sec) * 1000000000 + st.st_ctim.tv_nsec;
    s.inode = std::uint64_t(st.st_ino);
    return s;
}

FileIndex::FileIndex(fs::path file) : file_(std::move(file)) {
    if (file_.empty()) return;
    std::ifstream in(file_);
    if (!in) return;
    json j = json::parse(in, nullptr, false);
    // A damaged or foreign index is only lost work: start empty.
    if (j.is_discarded() || j.value("version", 0) != kIndexVersion || !j["files"].is_object()) return;
    for (auto& [path, e] : j["files"].items()) {
        Entry entry;
        entry.stat = {e.value("size", std::uint64_t(0)), e.value("mtime_ns", std::int64_t(0)),
                      e.value("ctime_ns", std::int64_t(0)), e.value("inode", std::uint64_t(0))};
        entry.hash = e.value("hash", "");
        if (e.contains("facts")) entry.facts = e["facts"];
        entries_.emplace(path, std::move(entry));
    }
}

FileIndex::Entry& FileIndex::current(const fs::path& path) {
    std::string key = normal(path);
    FileStat st = statFile(path);
    std::unique_lock lock(mutex_);
    auto it = entries_.find(key);
    if (it != entries_.end() && it->second.stat == st && !it->second.hash.empty()) {
        ++reused_;
        return it->second;
    }
    lock.unlock();
    std::string h = hashFile(path);  // outside the lock: hashing is the slow part
    lock.lock();
    Entry& e = entries_[key];
    json oldFacts = e.hash == h ? e.facts : json::object();  // same bytes: derived facts still hold
    e = Entry{st, h, oldFacts};
    ++hashed_;
    dirty_ = true;
    return e;
}

std::string FileIndex::hash(const fs::path& path) {
    Entry& e = current(path);
    std::lock_guard lock(mutex_);
    return e.hash;
}

json FileIndex::facts(const fs::path& path, const std::string& name) {
    Entry& e = current(path);
    std::lock_guard lock(mutex_);
    return e.facts.contains(name) ? e.facts[name] : json();
}

void FileIndex::setFacts(const fs::path& path, const std::string& name, json value) {
    Entry& e = current(path);
    std::lock_guard lock(mutex_);
    e.facts[name] = std::move(value);
    dirty_ = true;
}

void FileIndex::save() const {
    std::lock_guard lock(mutex_);
    if (file_.empty() || !dirty_) return;
    json files = json::object();
    for (const auto& [path, e] : entries_)
        files[path] = {{"size", e.stat.size}, {"mtime_ns", e.stat.mtimeNs}, {"ctime_ns", e.stat.ctimeNs},
                       {"inode", e.stat.inode}, {"hash", e.hash}, {"facts", e.facts}};
    fs::create_directories(file_.parent_path());
    writeFileAtomic(file_, json({{"version", kIndexVersion}, {"files", files}}).dump() + "\n");
}

}  // namespace heliograph::engine
