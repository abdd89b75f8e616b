// The Import stage: any scene file Heliograph reads (USD text layers and packages, glTF) into the
// neutral scene model, chosen by extension; and a description of an imported scene for
// `heliograph inspect` that includes each mesh's counts after subdivision.
#pragma once

#include "formats/scene.h"
#include "formats/usd/stage.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <string>

namespace heliograph::import {

struct ImportOptions {
    std::map<std::string, std::string> variantSelections;  // USD --variant set=selection
    // USD --variant-fallback set=a,b: for a set with no selection, the first of these it has
    // (OpenUSD's default: none).
    std::map<std::string, std::vector<std::string>> variantFallbacks;
    std::string sessionLayer;  // USD --session-layer FILE: stronger than the scene's layers
    // External files must resolve inside one of these (--asset-root, repeatable; none: the
    // scene's directory; the commands fill in their defaults with defaultAssetRoot).
    std::vector<std::string> assetRoots;
    bool allowOutsideRoot = false;  // --allow-outside-root
};

// The asset root of a command that reads one scene file (render, inspect): the current directory
// when the file lies below it (a kit's shot layer reading ../geo and ../materials from where the
// user stands), else the file's own directory. `run` and `plan` root at the directory they read.
std::string defaultAssetRoot(const std::filesystem::path& scene);

// The USD stage options these import options stand for.
usd::StageOptions usdStageOptions(const ImportOptions& options);

// "standin=render,anim" -> {"standin", {"render", "anim"}}; InputError naming `flag` otherwise.
std::pair<std::string, std::vector<std::string>> parseVariantFallback(const std::string& text, const std::string& flag);
// "shading=hero" -> {"shading", "hero"}; InputError naming `flag` otherwise.
std::pair<std::string, std::string> parseVariantSelection(const std::string& text, const std::string& flag);

enum class SceneFormat { Usd, Gltf, Unknown };
SceneFormat sceneFormat(const std::filesystem::path& path);  // by extension

// Throws InputError for an unknown extension or bad content.
scene::Scene importScene(const std::filesystem::path& path, const ImportOptions& options = {});

// Meshes (with face/vertex counts before and after refinement at `level`), materials, lights,
// cameras, up axis, scale and world bounds.
nlohmann::json describeScene(const scene::Scene& scene, int level);

}  // namespace heliograph::import
