// The Import stage: any scene file Heliograph reads (USD text layers and packages, glTF) into the
// neutral scene model, chosen by extension; and a description of an imported scene for
// `heliograph inspect` that includes each mesh's counts after subdivision.
#pragma once

#include "formats/scene.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <string>

namespace heliograph::import {

struct ImportOptions {
    std::map<std::string, std::string> variantSelections;  // USD --variant set=selection
    std::string assetRoot;          // external files must resolve inside it (default: the scene's dir)
    bool allowOutsideRoot = false;  // --allow-outside-root
};

enum class SceneFormat { Usd, Gltf, Unknown };
SceneFormat sceneFormat(const std::filesystem::path& path);  // by extension

// Throws InputError for an unknown extension or bad content.
scene::Scene importScene(const std::filesystem::path& path, const ImportOptions& options = {});

// Meshes (with face/vertex counts before and after refinement at `level`), materials, lights,
// cameras, up axis, scale and world bounds.
nlohmann::json describeScene(const scene::Scene& scene, int level);

}  // namespace heliograph::import
