// Pieces of the glTF importer shared by its translation units.
#pragma once

#include "formats/scene.h"

#include <tiny_gltf.h>

#include <cstdint>
#include <filesystem>
#include <span>
#include <map>
#include <string>
#include <vector>

namespace heliograph::gltf::detail {

struct Context {
    std::filesystem::path file;
    const tinygltf::Model* model = nullptr;
    scene::Scene* scene = nullptr;
    std::map<int, std::vector<std::uint8_t>> embeddedImages;  // image index → encoded bytes
    std::vector<std::filesystem::path> assetRoots;  // external files must resolve inside one of them
    bool allowOutsideRoot = false;
    const std::span<const std::uint8_t>* memory = nullptr;  // the file's bytes when not on disk
};

[[noreturn]] void fail(const Context& ctx, const std::string& what);
void warn(const Context& ctx, const std::string& what);

// Accessor `index` as `count × components` floats. `types` lists the accepted TINYGLTF_TYPE_*,
// `componentTypes` the accepted TINYGLTF_COMPONENT_TYPE_*. Integer components are normalised
// when the accessor says so or `forceNormalize` is set (COLOR_0). Sparse accessors are applied.
std::vector<float> readFloats(const Context& ctx, int index, const std::vector<int>& types,
                              const std::vector<int>& componentTypes, bool forceNormalize,
                              const std::string& what, int* components);

// Accessor `index` as unsigned scalar indices (ubyte, ushort, uint).
std::vector<std::uint32_t> readIndices(const Context& ctx, int index, const std::string& what);

// All materials of the model, in order.
void importMaterials(Context& ctx);

}  // namespace heliograph::gltf::detail
