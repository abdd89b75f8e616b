// glTF import from memory (importGltfBytes): glb when the input starts with the glb magic, else
// JSON; a buffer naming an external file is refused as missing, so nothing is read from disk.
// The imported meshes then go through subdivision.
#include "formats/gltf/gltf_import.h"
#include "pipeline/core/error.h"
#include "tests/fuzz/fuzz_support.h"

namespace heliograph::fuzz {

int gltf(const std::uint8_t* data, std::size_t size) {
    const bool glb = asText(data, size).substr(0, 4) == "glTF";
    try {
        refineSmallMeshes(gltf::importGltfBytes(std::span<const std::uint8_t>(data, size),
                                                glb ? "/heliograph-fuzz/fuzz.glb" : "/heliograph-fuzz/fuzz.gltf"));
    } catch (const InputError&) {
    }
    return 0;
}

}  // namespace heliograph::fuzz

HELIOGRAPH_FUZZ_ENTRY(gltf)
