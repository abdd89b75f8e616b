// Where layers and textures come from: plain files, or members of a .usdz package addressed as
// "pkg.usdz[inner/path]". Relative asset paths resolve against the layer that authored them.
// Every asset must also stay inside the asset root (the root layer's directory unless given), so
// a scene from elsewhere cannot make us read @../../../../etc/passwd@; see withinRoot().
#pragma once

#include "formats/usd/usdz.h"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace heliograph::usd {

// Assets held in memory, by absolute normalised path: the layers, packages and textures of a stage
// that has no file on disk (the fuzzers; OpenUSD serves the same through an ArResolver's
// in-memory assets). A stage given them reads nothing else: a path not in the map does not exist.
using MemoryAssets = std::map<std::string, std::string>;

// Splits "pkg.usdz[inner]" into package and member; false for plain paths.
bool splitPackagePath(const std::string& id, std::string& package, std::string& member);

// The error for an asset outside the root: where it resolves, the root, and the two ways out.
std::string outsideRootMessage(const std::string& authored, const std::string& resolved, const std::string& root);

class AssetResolver {
public:
    // Resolves `authored` (as written in a layer) against the identifier of the authoring layer.
    // Returns "" for an empty asset path.
    std::string resolve(const std::string& authored, const std::string& anchorLayer) const;
    // The bytes of a resolved asset, or nullopt when it does not exist.
    std::optional<std::string> read(const std::string& resolved);
    // The same bytes without a copy: a plain file memory-mapped, a package member as a view into
    // its (mapped) package. Throws InputError when an existing file cannot be mapped.
    std::optional<SharedBytes> bytes(const std::string& resolved);
    bool exists(const std::string& resolved);
    // Opens the package at `path` (cached).
    std::shared_ptr<const UsdzPackage> package(const std::string& path);

    // directories:  the asset roots (--asset-root, repeatable): an asset inside any of them is
    //               inside; none = no rule (everything is within).
    // allowOutside: --allow-outside-root: keep the roots for messages but refuse nothing.
    void setRoots(const std::vector<std::string>& directories, bool allowOutside);
    // The roots as a message names them ("/a" or "/a, /b").
    std::string root() const;
    // Serves every asset from `assets` instead of the filesystem (null: the filesystem).
    void setMemoryAssets(std::shared_ptr<const MemoryAssets> assets) { memory_ = std::move(assets); }
    bool inMemory() const { return memory_ != nullptr; }
    // Whether `resolved` (a plain path or a package member) lies inside a root. The test is
    // lexical, on absolute normalised paths: ".." that climbs above the root is outside.
    bool withinRoot(const std::string& resolved) const;

private:
    std::vector<std::string> roots_;
    bool allowOutside_ = true;
    std::map<std::string, std::shared_ptr<const UsdzPackage>> packages_;
    std::shared_ptr<const MemoryAssets> memory_;
    const std::string* memoryAsset(const std::string& path) const;
    bool isFile(const std::string& path) const;  // a regular file, or an asset in memory
};

}  // namespace heliograph::usd
