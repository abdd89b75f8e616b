// The neutral scene as a USD layer (usda text) that OpenUSD itself opens: what `run` publishes
// beside turntable.usda for a glTF scene, since OpenUSD composes a .gltf only through a glTF
// file-format plugin. The layer's default prim "Asset" (kind component) holds:
//   Geom/<instance>   one UsdGeomMesh per placed mesh (its world matrix as xformOp:transform;
//                     points, faces, normals / st / displayColor / displayOpacity primvars with
//                     their interpolation and indices, subdivision tags, GeomSubsets bound by
//                     familyName materialBind)
//   Looks/<material>  UsdPreviewSurface networks: UsdUVTexture (scale/bias carry the glTF
//                     factors, normal scale and occlusion strength), UsdTransform2d,
//                     UsdPrimvarReader_float2 "st", or a UsdPrimvarReader_float3 "displayColor"
//   Lights/, Cameras/ UsdLux lights (a spot as a point SphereLight with ShapingAPI) and
//                     UsdGeomCameras
// Layer metadata keeps the scene's upAxis and metersPerUnit. Text is deterministic (shortest
// round-trip numbers, the scene's order). What UsdPreviewSurface cannot say (vertex colours
// multiplying a texture or a factor, a glTF light's range) is dropped with a warning.
#pragma once

#include "formats/scene.h"

#include <functional>
#include <string>
#include <vector>

namespace heliograph::usd {

struct SceneLayer {
    std::string text;
    std::vector<std::string> warnings;
};

// textureFile: the asset path the layer writes for a texture (relative to the layer), or "" to
// leave the texture out (its factor stays).
using TextureFileFn = std::function<std::string(const scene::TextureRef&)>;

SceneLayer sceneLayerUsda(const scene::Scene& scene, const TextureFileFn& textureFile);

}  // namespace heliograph::usd
