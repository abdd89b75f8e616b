// What Publish writes for a scene OpenUSD cannot open itself (a glTF file: OpenUSD composes one
// only through a glTF file-format plugin): the imported scene as asset.usda (usd::sceneLayerUsda)
// and the textures it names under textures/, so turntable.usda references a layer every USD
// tool opens and every path it names resolves inside OUT/<stem>/.
#pragma once

#include "formats/scene.h"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace heliograph::publish {

inline constexpr const char* kAssetLayerFile = "asset.usda";

struct AssetLayer {
    std::string text;  // asset.usda
    std::vector<std::pair<std::string, std::vector<std::uint8_t>>> textures;  // textures/<name>, bytes
    std::vector<std::string> warnings;
};

// Throws InputError when a texture file the scene names cannot be read.
AssetLayer assetLayer(const scene::Scene& scene);

// Whether the scene file is one OpenUSD opens without a plugin (usda, usdc, usd, usdz).
bool openUsdOpens(const std::string& scenePath);

}  // namespace heliograph::publish
