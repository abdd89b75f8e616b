// A MaterialX document through the reader that presents it as a USD layer (in memory), then,
// when it reads, composed under a fixed usda layer that references its /MaterialX/Materials and
// binds a sphere to each material (at most 16), and imported: the shading models and the node
// graph folding run on whatever the document connects, cycles and type mismatches included.
// Both layers are in memory (fuzz_stage.h), so a document cannot make the fuzzer read the rest
// of the machine through a filename.
#include <fmt/format.h>

#include "formats/usd/import.h"
#include "formats/usd/mtlx_layer.h"
#include "formats/usd/stage.h"
#include "pipeline/core/error.h"
#include "tests/fuzz/fuzz_stage.h"
#include "tests/fuzz/fuzz_support.h"

namespace heliograph::fuzz {

int mtlx(const std::uint8_t* data, std::size_t size) {
    const std::string_view text = asText(data, size);
    std::shared_ptr<usd::Layer> layer;
    try {
        layer = usd::readMtlxLayer(text, "fuzz.mtlx");
    } catch (const InputError&) {
        return 0;
    }
    std::string root = "#usda 1.0\ndef Scope \"Looks\" ( references = @./fuzz.mtlx@</MaterialX/Materials> ) {}\n";
    if (const usd::Spec* materials = layer->spec(usd::SdfPath("/MaterialX/Materials"))) {
        int n = 0;
        for (const std::string& name : materials->primChildren) {
            if (++n > 16) break;
            root += fmt::format(
                "def Sphere \"S{}\" ( prepend apiSchemas = [\"MaterialBindingAPI\"] ) "
                "{{ rel material:binding = </Looks/{}> }}\n",
                n, name);
        }
    }
    try {
        const std::string rootPath = memoryPath("root.usda");
        importMemoryStage(rootPath, {{rootPath, root}, {memoryPath("fuzz.mtlx"), std::string(text)}});
    } catch (const InputError&) {
    }
    return 0;
}

}  // namespace heliograph::fuzz

HELIOGRAPH_FUZZ_ENTRY(mtlx)
