// The content-addressed artifact cache. An entry is a directory named by its stage key:
//   ROOT/objects/<first two hex digits>/<key>/manifest.json + the artifact's files
// The manifest lists every file with its byte count and XXH3-128 hash. Entries are built in
// ROOT/tmp/ and renamed into place (each file fsync'ed, then the directory), so a reader sees a
// whole entry or none; killing a writer at any instant leaves at most a stale temp directory,
// which the next process removes. Every read is verified against the manifest: a corrupted entry
// throws CorruptEntry and is moved aside, never used. Artifacts are bytes (KTX2/EXR/PNG/JSON/
// binary scenes); GPU handles never reach this directory (the seed's save bug).
//
// Concurrency: lock(key) takes an exclusive flock on ROOT/locks/<key>.lock; the executor holds it
// while it builds a key, so two processes never build the same key at once: the second waits,
// then finds the entry and reads it. Readers take the same lock shared; gc evicts only entries
// whose lock it can take exclusively without waiting.
#pragma once

#include "pipeline/engine/file_lock.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace heliograph::engine {

class CorruptEntry : public std::runtime_error {
public:
    CorruptEntry(const std::string& key, const std::string& what)
        : std::runtime_error("cache entry " + key + ": " + what), key(key) {}
    std::string key;
};

// A verified view of one entry: files are read whole and checked against their manifest hash.
class ArtifactReader {
public:
    ArtifactReader(std::string key, std::filesystem::path dir, nlohmann::json manifest);
    const std::string& key() const { return key_; }
    const std::filesystem::path& dir() const { return dir_; }
    const nlohmann::json& manifest() const { return manifest_; }
    bool has(const std::string& name) const;
    std::vector<std::string> files() const;                 // names in the manifest, sorted
    std::vector<std::uint8_t> read(const std::string& name) const;  // throws CorruptEntry
    std::string readText(const std::string& name) const;
    std::string fileHash(const std::string& name) const;    // from the manifest

private:
    std::string key_;
    std::filesystem::path dir_;
    nlohmann::json manifest_;
};

// Collects an entry's files in a temporary directory; commit() publishes it under its key.
class ArtifactWriter {
public:
    ~ArtifactWriter();  // removes the temporary directory unless committed
    ArtifactWriter(const ArtifactWriter&) = delete;
    ArtifactWriter& operator=(const ArtifactWriter&) = delete;

    const std::filesystem::path& dir() const { return dir_; }
    void write(const std::string& name, std::span<const std::uint8_t> bytes);
    void write(const std::string& name, const std::string& text);
    // A file some writer (e.g. image::writeExr) already wrote under dir()/name.
    void adopt(const std::string& name);

private:
    friend class ArtifactCache;
    ArtifactWriter() = default;
    std::string key_;
    std::filesystem::path dir_;
    std::filesystem::path root_;
    nlohmann::json files_ = nlohmann::json::object();
    bool committed_ = false;
};

struct CacheEntryInfo {
    std::string key;
    std::string stage;
    std::uint64_t bytes = 0;
    std::int64_t lastUsedNs = 0;  // mtime of manifest.json, refreshed by every read
    std::filesystem::path dir;
};

struct VerifyFinding {
    std::string key;
    std::string stage;
    std::string problem;  // empty: the entry is sound
};

class ArtifactCache {
public:
    explicit ArtifactCache(std::filesystem::path root);
    const std::filesystem::path& root() const { return root_; }

    // Whether an entry with a manifest exists (cheap: one stat; read() verifies the contents).
    bool contains(const std::string& key) const;
    // Opens an entry, checking that the manifest parses and every file has its recorded size
    // (hashes are checked by each read), and marks it used now. nullopt when absent; throws
    // CorruptEntry when damaged.
    std::optional<ArtifactReader> open(const std::string& key) const;
    std::unique_ptr<ArtifactWriter> create(const std::string& key) const;
    // Publishes the entry atomically with `info` (stage name, version, ...) in its manifest.
    void commit(ArtifactWriter& writer, const nlohmann::json& info) const;
    // Moves a damaged entry out of the way so it is rebuilt; its files are deleted.
    void discard(const std::string& key) const;

    FileLock lock(const std::string& key) const;       // exclusive, waits
    FileLock lockShared(const std::string& key) const;  // shared, waits

    std::vector<CacheEntryInfo> entries() const;
    // Hashes every file of every entry (or of one key) against its manifest.
    std::vector<VerifyFinding> verify() const;
    VerifyFinding verifyEntry(const std::string& key) const;
    // Evicts least-recently-used entries until the total is at most maxBytes; returns the
    // evicted entries. Entries another process holds locked are skipped.
    std::vector<CacheEntryInfo> gc(std::uint64_t maxBytes) const;
    // Removes temporary directories left by processes that no longer exist.
    void cleanStaleTemps() const;

    std::filesystem::path entryDir(const std::string& key) const;

private:
    std::filesystem::path lockFile(const std::string& key) const;
    std::filesystem::path root_;
};

// Where the cache lives unless --cache says: $XDG_CACHE_HOME/heliograph, else
// ~/.cache/heliograph, else a directory under the system's temporary directory.
std::filesystem::path defaultCacheDir();

// "2G", "512M", "100k", "12345" -> bytes; throws std::invalid_argument.
std::uint64_t parseByteSize(const std::string& text);

}  // namespace heliograph::engine
