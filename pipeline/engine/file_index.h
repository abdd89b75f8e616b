// The file index, like git's: (path, size, mtime_ns, ctime_ns, inode) -> content hash, plus small
// facts a caller derived from the content (the asset paths a layer names). An unchanged stat means
// the file is not read at all; a touched but unchanged file costs one re-hash and, since its hash
// is the same, changes no stage key. Thread-safe; saved atomically (last writer wins, which is
// harmless: the index only ever saves work).
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <mutex>
#include <string>
#include <unordered_map>

namespace heliograph::engine {

struct FileStat {
    std::uint64_t size = 0;
    std::int64_t mtimeNs = 0;
    std::int64_t ctimeNs = 0;
    std::uint64_t inode = 0;
    bool operator==(const FileStat&) const = default;
};

// Throws InputError naming the file when it cannot be stat'ed.
FileStat statFile(const std::filesystem::path& path);

class FileIndex {
public:
    // `file` empty: an in-memory index that is never saved.
    explicit FileIndex(std::filesystem::path file);

    // The content hash of `path` (absolute or relative; stored by absolute normal path).
    std::string hash(const std::filesystem::path& path);
    // Facts derived from the content (e.g. a layer's references) stored beside the hash; null
    // when the file changed since they were stored.
    nlohmann::json facts(const std::filesystem::path& path, const std::string& name);
    void setFacts(const std::filesystem::path& path, const std::string& name, nlohmann::json value);

    void save() const;

    std::uint64_t hashed() const { return hashed_; }  // files read this session
    std::uint64_t reused() const { return reused_; }  // files whose stat matched

private:
    struct Entry {
        FileStat stat;
        std::string hash;
        nlohmann::json facts = nlohmann::json::object();
    };
    Entry& current(const std::filesystem::path& path);

    std::filesystem::path file_;
    mutable std::mutex mutex_;
    std::unordered_map<std::string, Entry> entries_;
    std::uint64_t hashed_ = 0, reused_ = 0;
    bool dirty_ = false;
};

}  // namespace heliograph::engine
