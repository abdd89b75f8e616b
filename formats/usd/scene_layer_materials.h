// One scene::Material as a UsdPreviewSurface Material prim (scene_layer.h).
#pragma once

#include "formats/usd/scene_layer.h"

#include <string>
#include <vector>

namespace heliograph::usd {

// The "def Material" block named `name` at prim path `path`. vertexColors: some mesh bound to
// it has displayColor, which multiplies the base colour (glTF COLOR_0).
std::string previewSurfaceMaterial(const scene::Material& m, const std::string& name, const std::string& path,
                                   bool vertexColors, const TextureFileFn& textureFile,
                                   std::vector<std::string>& warnings);

}  // namespace heliograph::usd
