// The boundary between the heliograph binary and the colour module (libheliograph_colour.so),
// which alone links OpenColorIO; loaded on first use (colour_loader.h). Both sides are built
// from this header in the same build; `abi` guards against a module from another one.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/core/module_call.h"

namespace heliograph::colour {

inline constexpr int kColourModuleAbi = 2;

// What a config offers. config: a .ocio file, or "" for the built-in config.
struct ConfigInfo {
    std::string renderingSpace;  // the config's name for linear Rec.709
    std::string defaultDisplay, defaultView;
    std::vector<std::pair<std::string, std::vector<std::string>>> displays;  // display, its views
    std::vector<std::string> colorSpaces;
    std::string cacheId;  // OpenColorIO's identity of the config's content
};

struct ColourModule {
    int abi = kColourModuleAbi;
    // Each returns what it threw (module_call.h). rgba: `pixels` RGBA floats, converted in
    // place (alpha untouched).
    ModuleError (*describe)(const std::string& config, ConfigInfo& out);
    ModuleError (*toRendering)(const std::string& config, const std::string& space, float* rgba, std::size_t pixels);
    ModuleError (*toDisplay)(const std::string& config, const std::string& display, const std::string& view,
                             float* rgba, std::size_t pixels);
    // The processor's identity, for keys: the same id, the same conversion.
    ModuleError (*displayCacheId)(const std::string& config, const std::string& display, const std::string& view,
                                  std::string& out);
};

}  // namespace heliograph::colour

extern "C" const heliograph::colour::ColourModule* heliograph_colour_module();
