// glTF import (importGltf reads a path): a scratch .glb when the input starts with the glb
// magic, else a scratch .gltf (whose external buffers and images resolve in the scratch
// directory); the imported meshes then go through subdivision.
#include "formats/gltf/gltf_import.h"
#include "pipeline/core/error.h"
#include "tests/fuzz/fuzz_support.h"

namespace heliograph::fuzz {

int gltf(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes = asText(data, size);
    const bool glb = bytes.substr(0, 4) == "glTF";
    try {
        scene::Scene s = gltf::importGltf(writeScratch(glb ? "fuzz.glb" : "fuzz.gltf", bytes));
        refineSmallMeshes(s);
    } catch (const InputError&) {
    }
    return 0;
}

}  // namespace heliograph::fuzz

HELIOGRAPH_FUZZ_ENTRY(gltf)
