// Where an InputSignal goes in the scene model's material: a factor and, for a texture, the
// slot's TextureRef (the signal's scale and bias become the texture's; the factor is then 1).
// Shared by the UsdPreviewSurface reader and the MaterialX shading models.
#pragma once

#include <string>
#include <vector>

#include "formats/usd/shading.h"
#include "formats/usd/shading_signal.h"

namespace heliograph::usd {

struct SlotContext {
    const Prim& surface;     // for warnings
    ConvertedMaterial& out;  // the uv and colour primvars are recorded here
    std::vector<std::string>& warnings;
};

// A colour input: a constant sets `factor`; a texture fills `tex` (factor 1). Unset keeps
// `factor`. False when the signal was not usable.
bool colorSlot(SlotContext& c, const std::string& input, const InputSignal& s, glm::vec3& factor,
               scene::TextureRef& tex);
// The base colour: as colorSlot, and a primvar (of any name) sets out.colorPrimvar and
// material.vertexColor, the primvar's scale becoming the factor.
bool baseColorSlot(SlotContext& c, const std::string& input, const InputSignal& s, glm::vec3& factor,
                   scene::TextureRef& tex);
// A scalar input: as colorSlot, the texture read through one channel.
bool scalarSlot(SlotContext& c, const std::string& input, const InputSignal& s, float& factor, scene::TextureRef& tex);
// A scalar input that has no texture slot (ior, coat weight): constants only, else `fallback`
// and a warning.
float constantOnly(SlotContext& c, const std::string& input, const InputSignal& s, float fallback);
glm::vec3 constantColor(SlotContext& c, const std::string& input, const InputSignal& s, glm::vec3 fallback);
// The normal input: a normal-mapped texture into m.normalTexture (and m.normalScale).
void normalSlot(SlotContext& c, const std::string& input, const InputSignal& s, scene::Material& m);

// A clear coat folded into the single GGX lobe the renderer has (it has no second one): the
// base is seen through a coat of `color`, and a coat smoother than the base replaces its
// roughness in proportion to `weight`, at the coat's Fresnel if that is stronger. README lists
// the size of what this leaves out against Storm's two-lobe UsdPreviewSurface.
void foldCoat(scene::Material& m, float weight, glm::vec3 color, float roughness, float ior);

}  // namespace heliograph::usd
