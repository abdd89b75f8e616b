// Textures into the rendering space. Every texture whose colour space was declared
// (TextureRef::colorSpace) is resolved: sRGB names mark it sRGB (the GPU decodes it), raw and
// linear Rec.709 names mark it linear, and any other colour space is converted by OpenColorIO:
// the image is decoded, converted into linear Rec.709 and embedded in the TextureRef as a
// half-float EXR (bytes; colorSpace becomes lin_rec709), so the renderer reads it as it reads
// any linear float texture. Only a conversion loads OpenColorIO.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "formats/scene.h"

namespace heliograph::colour {

// Whether some texture declares a colour space at all (resolveTextureSpaces has work), and
// whether one of them needs OpenColorIO.
bool declaresColourSpace(const scene::Scene& scene);
bool needsConversion(const scene::Scene& scene);

struct TextureSpaceReport {
    std::size_t converted = 0;
    std::vector<std::string> warnings;  // colour spaces the config does not know (read as stored)
};

// config: the --ocio / $OCIO file, or empty for the built-in config. A texture that cannot be
// decoded is left for the renderer (which falls back to the material's factor with a warning).
TextureSpaceReport resolveTextureSpaces(scene::Scene& scene, const std::filesystem::path& config);

}  // namespace heliograph::colour
