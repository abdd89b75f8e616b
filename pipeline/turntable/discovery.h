// Scene discovery: every .usda/.usd/.usdc/.usdz/.gltf/.glb under a directory that no other layer
// in the directory references, sublayers or payloads is a scene; a referenced cage or a lighting
// sublayer is not. Discovery is a light scan, not composition: the asset paths (@...@) of each
// text layer, the asset-valued fields of each crate layer, what a .usdz's layers name outside it
// and the buffer/image URIs of each .gltf and .glb (asset_scan.h), kept in the file index so an
// unchanged file is not even read. The same scan gives each scene's layer closure for the Import key.
#pragma once

#include "pipeline/engine/file_index.h"

#include <filesystem>
#include <string>
#include <vector>

namespace heliograph::turntable {

struct DiscoveredScene {
    std::filesystem::path path;  // absolute
    std::string stem;            // OUT/<stem>/; made unique by its directory when two files share one
    // (path relative to the scene's directory, absolute path) of the scene file and every layer
    // it composes, transitively; images are not layers (they are keyed where they are read).
    std::vector<std::pair<std::string, std::filesystem::path>> layers;
    std::vector<std::string> missing;  // referenced layers that do not exist (Import will fail)
};

struct NotAScene {
    std::filesystem::path path;
    std::string reason;
};

struct Discovery {
    std::vector<DiscoveredScene> scenes;  // sorted by path
    std::vector<NotAScene> others;
};

bool isSceneExtension(const std::filesystem::path& p);

// dir: the asset directory. skip: a directory inside it not to scan (the output directory).
// Throws InputError when dir is not a directory.
Discovery discoverScenes(const std::filesystem::path& dir, engine::FileIndex& index,
                         const std::filesystem::path& skip = {});

// The scenes `names` name (run --only), in discovery order: each name is a scene's stem (its
// OUT/<stem>/), its path relative to `dir`, or its file name. InputError("--only") for a name that
// names no scene, with the nearest stem or the reason the file is not a scene.
std::vector<DiscoveredScene> selectScenes(const Discovery& found, const std::vector<std::string>& names,
                                          const std::filesystem::path& dir);

// One scene file's layer closure (the scene itself first among them), by the same light scan:
// (path relative to the scene's directory, absolute path) of every layer it composes,
// transitively, and the referenced layers that do not exist.
struct LayerClosure {
    std::vector<std::pair<std::string, std::filesystem::path>> layers;
    std::vector<std::string> missing;
};
LayerClosure layerClosure(const std::filesystem::path& scene, engine::FileIndex& index);

// The asset paths a layer, package or glTF file names, as written (the light scan).
std::vector<std::string> scanAssetPaths(const std::filesystem::path& file);

}  // namespace heliograph::turntable
