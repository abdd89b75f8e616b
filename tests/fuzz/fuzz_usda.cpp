// USDA text through the parser, then (when it parses) through composition and import: the input
// is the root layer of a stage in the scratch directory, beside a fixed layer `other.usda` that
// references, payloads and sublayers may name. The asset root is the scratch directory, so an
// input cannot make the fuzzer read the rest of the machine.
#include "formats/usd/import.h"
#include "formats/usd/parser.h"
#include "formats/usd/stage.h"
#include "pipeline/core/error.h"
#include "tests/fuzz/fuzz_support.h"

namespace heliograph::fuzz {

int usda(const std::uint8_t* data, std::size_t size) {
    static const bool once = [] {
        writeScratch("other.usda",
                     "#usda 1.0\n(\n    defaultPrim = \"A\"\n)\ndef Xform \"A\" {\n    def Mesh \"M\" {\n"
                     "        point3f[] points = [(0,0,0), (1,0,0), (1,1,0), (0,1,0)]\n"
                     "        int[] faceVertexCounts = [4]\n        int[] faceVertexIndices = [0, 1, 2, 3]\n    }\n}\n"
                     "class \"C\" {\n    float x = 1\n}\n");
        return true;
    }();
    (void)once;
    const std::string_view text = asText(data, size);
    try {
        usd::parseUsda(text, "fuzz.usda");
    } catch (const InputError&) {
        return 0;
    }
    try {
        const auto root = writeScratch("fuzz.usda", text);
        usd::StageOptions options;
        options.assetRoots = {scratch().string()};
        auto stage = usd::Stage::open(root.string(), options);
        scene::Scene s = usd::importStage(*stage);
        refineSmallMeshes(s);
    } catch (const InputError&) {
    }
    return 0;
}

}  // namespace heliograph::fuzz

HELIOGRAPH_FUZZ_ENTRY(usda)
