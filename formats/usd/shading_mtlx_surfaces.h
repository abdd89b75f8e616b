// MaterialX's physically based shading models mapped onto the scene model's metallic-roughness
// material: standard_surface (Autodesk Standard Surface 1.0), open_pbr_surface (OpenPBR 1.1)
// and gltf_pbr. Base colour and weight, metalness, specular roughness, specular weight, colour
// and IOR (folded into the dielectric's F0), coat (shading_slots.h's foldCoat), emission,
// opacity and the normal map are read; every lobe the renderer does not have (transmission,
// subsurface, sheen, fuzz, thin film, anisotropy) is a warning when it is authored non-zero.
// ND_UsdPreviewSurface_surfaceshader is read by shading.cpp with the native UsdPreviewSurface.
#pragma once

#include <string>
#include <vector>

#include "formats/usd/shading.h"
#include "formats/usd/shading_mtlx_graph.h"

namespace heliograph::usd {

// Whether `id` names one of the models above.
bool isMtlxSurfaceModel(const std::string& id);

void convertMtlxSurface(const Stage& stage, const Prim& surface, const std::string& id, MtlxNodeReader& nodes,
                        ConvertedMaterial& out, std::vector<std::string>& warnings);

// The index of refraction whose normal-incidence reflectance is `weight * tint * F0(ior)`
// (the luminance of the tint): how a specular weight and colour reach a model with F0 from
// the IOR alone.
float effectiveIor(float weight, glm::vec3 tint, float ior);

}  // namespace heliograph::usd
