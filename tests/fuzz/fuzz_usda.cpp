// USDA text through the parser, composition and import: the input is the root layer of an
// in-memory stage (parsed once, by Stage::open), beside a fixed layer `other.usda` that
// references, payloads and sublayers may name. Nothing is read from or written to disk.
#include "pipeline/core/error.h"
#include "tests/fuzz/fuzz_stage.h"
#include "tests/fuzz/fuzz_support.h"

namespace heliograph::fuzz {

namespace {
const char* const kOther =
    "#usda 1.0\n(\n    defaultPrim = \"A\"\n)\ndef Xform \"A\" {\n    def Mesh \"M\" {\n"
    "        point3f[] points = [(0,0,0), (1,0,0), (1,1,0), (0,1,0)]\n"
    "        int[] faceVertexCounts = [4]\n        int[] faceVertexIndices = [0, 1, 2, 3]\n    }\n}\n"
    "class \"C\" {\n    float x = 1\n}\n";
}  // namespace

int usda(const std::uint8_t* data, std::size_t size) {
    const std::string root = memoryPath("fuzz.usda");
    try {
        refineSmallMeshes(importMemoryStage(root, {{root, std::string(asText(data, size))}, {memoryPath("other.usda"), kOther}}));
    } catch (const InputError&) {
    }
    return 0;
}

}  // namespace heliograph::fuzz

HELIOGRAPH_FUZZ_ENTRY(usda)
