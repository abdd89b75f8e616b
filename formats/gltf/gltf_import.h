// glTF 2.0 import (.gltf with external or data-URI buffers, .glb) into the neutral scene model.
#pragma once

#include "formats/scene.h"

#include <cstdint>
#include <filesystem>
#include <span>

namespace heliograph::gltf {

// Reads `path` (.gltf or .glb; other extensions are sniffed by the glb magic) into a Scene:
// one scene::Mesh per primitive (scheme None, triangles, V flipped to the lower-left origin), one
// Instance per (node, primitive), materials with their textures, KHR_lights_punctual lights and
// cameras placed by their nodes. upAxis Y, metersPerUnit 1. Every accessor is bounds-checked:
// malformed files throw InputError naming the file, never read out of range.
struct GltfOptions {
    // External buffers and images must resolve inside one of these directories (none: the file's
    // own); one outside is refused (InputError) unless allowOutsideRoot (--allow-outside-root).
    std::vector<std::string> assetRoots;
    bool allowOutsideRoot = false;
};

scene::Scene importGltf(const std::filesystem::path& path, const GltfOptions& options = {});

// The same for a file already in memory (the fuzzer): `path` names it in messages and decides
// .gltf/.glb as above (else the magic). Nothing is read from disk: a buffer that names an external
// file is refused as missing; external images stay paths, as they do for a file.
scene::Scene importGltfBytes(std::span<const std::uint8_t> bytes, const std::filesystem::path& path,
                             const GltfOptions& options = {});

}  // namespace heliograph::gltf
