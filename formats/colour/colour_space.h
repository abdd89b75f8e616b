// Colour spaces as Heliograph decides them without OpenColorIO: which declared texture colour
// spaces the GPU decodes by itself, and which need a conversion (colour_loader.h).
//
// The rendering space is linear Rec.709 (sRGB primaries, D65 white): every colour in the scene
// model is in it (formats/scene.h), as glTF's factors and UsdPreviewSurface's inputs are.
#pragma once

#include <optional>
#include <string>

namespace heliograph::colour {

inline constexpr const char* kRenderingSpace = "lin_rec709";

// How the renderer reads a texture's texels.
enum class TexelDecode {
    Srgb,     // sRGB-encoded Rec.709: the GPU's *_SRGB formats decode them exactly (no OpenColorIO)
    AsIs,     // raw data, or already linear Rec.709: read as stored (no OpenColorIO)
    Convert,  // any other colour space: OpenColorIO converts the texels into the rendering space
};

// declared: a USD sourceColorSpace token or colorSpace metadata, a MaterialX colorspace, or a
// colour space (or alias) of the active OCIO config. Names compare without case. "" and "auto"
// are not declarations (nullopt): the file's own rule applies, as the importers set
// TextureRef::srgb (glTF: sRGB for base colour and emissive; USD auto: sRGB for 8-bit colour
// inputs, linear for .exr/.hdr; raw otherwise).
std::optional<TexelDecode> texelDecode(const std::string& declared);

// True for the names of the rendering space's linear Rec.709 under the usual spellings.
bool isLinearRec709(const std::string& name);

}  // namespace heliograph::colour
