// The neutral scene model as bytes, for the Import and Subdivide artifacts: a versioned,
// little-endian, length-prefixed binary layout that round-trips every field of scene::Scene
// exactly (floats as their bits). decodeScene trusts nothing: every count is checked against
// the bytes left, so a damaged artifact throws instead of reading out of range.
#pragma once

#include "formats/scene.h"

#include <cstdint>
#include <span>
#include <vector>

namespace heliograph::scene {

// The layout's version: part of the magic, and of every key whose artifact holds a scene.
// 3: TextureRef::colorSpace, Light::normalize; 4: Material::vertexColor; 5: glTF materials set
// vertexColor (the renderer no longer reads the file's extension), so cached glTF imports redo;
// 6: Material::specularWorkflow, specularColor, specularThroughOpacity.
inline constexpr int kSceneCodecVersion = 6;

std::vector<std::uint8_t> encodeScene(const Scene& scene);
// Throws std::runtime_error for truncated, oversized or foreign data.
Scene decodeScene(std::span<const std::uint8_t> bytes);

}  // namespace heliograph::scene
