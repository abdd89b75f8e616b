// OpenColorIO from the heliograph binary: loads the colour module (libheliograph_colour.so, the
// only Heliograph code linked with OpenColorIO) on first use, so runs whose textures are all
// sRGB or raw and whose frames use the built-in views never create a config or a processor
// (pipeline/core/module_loader.h; OpenImageIO, which links OpenColorIO too, is a module as well).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "formats/colour/colour_module.h"

namespace heliograph::colour {

// config: a .ocio file, or empty for the built-in config. InputError naming the config file
// when it cannot be read or lacks what is asked for; std::runtime_error when the module fails.
ConfigInfo describeConfig(const std::filesystem::path& config);
// `pixels` RGBA floats from colour space `space` into linear Rec.709, in place.
void toRenderingSpace(const std::filesystem::path& config, const std::string& space, float* rgba, std::size_t pixels);
// `pixels` straight-alpha RGBA floats from linear Rec.709 through display/view, in place.
void toDisplay(const std::filesystem::path& config, const std::string& display, const std::string& view, float* rgba,
               std::size_t pixels);
std::string displayCacheId(const std::filesystem::path& config, const std::string& display, const std::string& view);

}  // namespace heliograph::colour
