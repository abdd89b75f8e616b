// Walking a composed UsdShade network: connections through NodeGraph and Material interface
// attributes to the shader output (or the interface value) behind an input, shader ids, and
// input values read through those connections. Shared by the UsdPreviewSurface reader and the
// MaterialX node reader.
#pragma once

#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "formats/scene.h"
#include "formats/usd/stage.h"

namespace heliograph::usd {

struct ShadeSource {
    const Prim* prim = nullptr;
    std::string property;  // "outputs:rgb" on a shader, or an interface attribute holding a value
};

// Follows the connection of `attr` on `prim` through NodeGraph/Material interface attributes to
// a Shader's output, or to the last interface attribute (which holds the value). Empty when
// unconnected.
ShadeSource connectedSource(const Stage& stage, const Prim& prim, const std::string& attr);

// info:id, or "".
std::string shaderId(const Stage& stage, const Prim& shader);

// An input's value: the interface attribute it is connected to, else its own. `layer` (may be
// null) gets the layer that authored it, `holder` (may be null) the prim holding it.
const Value* inputValue(const Stage& stage, const Prim& shader, const std::string& input, const Layer** layer,
                        const Prim** holder = nullptr);
std::optional<float> inputFloat(const Stage& stage, const Prim& shader, const std::string& input);
template <int N>
std::optional<glm::vec<N, float>> inputVec(const Stage& stage, const Prim& shader, const std::string& input);

// Resolves the asset in `input` of `shader` (a texture node's file) into `ref`: the path, a
// package member's bytes, the MIME type. False, with a warning naming the shader, when there is
// no file or it does not exist (the caller then uses the node's fallback). Throws InputError
// for a file outside the asset root.
bool resolveTextureFile(const Stage& stage, const Prim& shader, const std::string& input, scene::TextureRef& ref,
                        std::vector<std::string>& warnings);

// The colour space declared for the value of `input` (its colorSpace metadata, else the
// authoring layer's customLayerData colorSpace, as OpenUSD's MaterialX layers write it); "" when
// none is declared.
std::string declaredColorSpace(const Stage& stage, const Prim& shader, const std::string& input);

// A colour value in `colorSpace` as linear Rec.709 (the scene model's colours): srgb_texture
// is decoded, acescg (AP1 primaries) converted by its matrix, lin_rec709 / raw / "" kept.
// False (value kept) for a space it does not know.
bool toLinearRec709(glm::vec3& color, const std::string& colorSpace);

}  // namespace heliograph::usd
