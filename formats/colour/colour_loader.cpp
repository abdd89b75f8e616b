#include "formats/colour/colour_loader.h"

#include <stdexcept>

#include "pipeline/core/error.h"
#include "pipeline/core/module_loader.h"

namespace heliograph::colour {
namespace fs = std::filesystem;

namespace {

const ColourModule& module() {
    static const ColourModule* m =
        moduleTable<ColourModule>("libheliograph_colour.so", "heliograph_colour_module", kColourModuleAbi);
    if (!m) throw std::runtime_error("libheliograph_colour.so is from another build of heliograph");
    return *m;
}

// An OCIO failure on a user's config is bad input (the config names the file); on the
// built-in one it is ours.
void raise(const fs::path& config, const ModuleError& error) {
    if (!error.failed) return;
    if (config.empty()) throw std::runtime_error("OpenColorIO (built-in config): " + error.message);
    throw InputError(config.string(), error.message);
}

}  // namespace

ConfigInfo describeConfig(const fs::path& config) {
    if (!config.empty() && !fs::is_regular_file(config)) throw InputError(config.string(), "no such OCIO config");
    ConfigInfo info;
    raise(config, module().describe(config.string(), info));
    return info;
}

void toRenderingSpace(const fs::path& config, const std::string& space, float* rgba, std::size_t pixels) {
    raise(config, module().toRendering(config.string(), space, rgba, pixels));
}

void toDisplay(const fs::path& config, const std::string& display, const std::string& view, float* rgba,
               std::size_t pixels) {
    raise(config, module().toDisplay(config.string(), display, view, rgba, pixels));
}

std::string displayCacheId(const fs::path& config, const std::string& display, const std::string& view) {
    std::string id;
    raise(config, module().displayCacheId(config.string(), display, view, id));
    return id;
}

}  // namespace heliograph::colour
