// UsdShade → scene::Material: Material → UsdPreviewSurface, its textures (UsdUVTexture),
// primvar readers and UsdTransform2d.
#pragma once

#include <string>
#include <vector>

#include "formats/scene.h"
#include "formats/usd/stage.h"

namespace heliograph::usd {

struct ConvertedMaterial {
    scene::Material material;
    std::string stPrimvar;  // varname of the primvar reader feeding texture st, if any
    // diffuseColor driven by a primvar reader (material.vertexColor): the primvar each bound mesh
    // carries as its displayColor, and what a mesh without it shows (the reader's fallback).
    std::string colorPrimvar;
    glm::vec3 colorPrimvarFallback{0.0f};
    // opacity driven by a primvar reader (material.vertexColor, blended): the primvar each bound
    // mesh carries as its displayOpacity, and the reader's fallback for a mesh without it.
    std::string opacityPrimvar;
    float opacityPrimvarFallback = 1.0f;
};

// Converts the Material prim `material`. Unsupported networks fall back to the preview defaults;
// notes go to `warnings`.
ConvertedMaterial convertMaterial(const Stage& stage, const Prim& material, std::vector<std::string>& warnings);

// The shader prim behind Material `outputs:surface` (through NodeGraphs), or nullptr.
const Prim* surfaceShader(const Stage& stage, const Prim& material);

}  // namespace heliograph::usd
