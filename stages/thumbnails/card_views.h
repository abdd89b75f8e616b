// Where the asset thumbnail and the six cards are seen from, as usd-wg/assets publishes them:
// thumbnails/<name>.png, a square three-quarter view (the turntable's own framing of frame 0),
// and cards/<name>_XPos.png ... _ZNeg.png, each the asset seen from outside that face of its
// bounding box, looking in, framed to the box's silhouette from there, the stage's up axis up
// (the card from above is a plan with the front at the bottom; the one from below has the front
// at the top).
//
// Cards are orthographic in USD's model; the renderer draws perspective cameras only, so each
// card is seen from 100 radii away through the matching telephoto lens: the scale at the box's
// near and far sides differs by 2 % (1 / 50), not by the tens of percent of a normal lens.
#pragma once

#include <array>
#include <string>

#include "formats/scene.h"

namespace heliograph::thumbnails {

inline constexpr std::array<const char*, 6> kCardFaces = {"XPos", "XNeg", "YPos", "YNeg", "ZPos", "ZNeg"};

struct CardView {
    std::string face;          // "XPos", ..., or "thumbnail"
    scene::Camera camera;      // looks down its local -Z with +Y up
    std::uint32_t width = 0, height = 0;
};

// The six cards of `bounds` (world space), the longer image side `size` pixels.
std::array<CardView, 6> cardViews(const scene::Bounds& bounds, scene::UpAxis up, std::uint32_t size);

// Name of the camera the renderer is pointed at for card `face` (added to a copy of the scene).
std::string cardCameraName(const std::string& face);

// The layer that points USD tools at the pictures (usd-wg's <name>_thumbnail.usda):
//   it sublayers the asset, and over its default prim applies AssetPreviewsAPI (assetInfo
//   previews:thumbnails:default:defaultImage = the thumbnail) and GeomModelAPI with
//   model:cardGeometry = "box" and model:cardTexture{X,Y,Z}{Pos,Neg} = the cards, so that
//   switching the model's draw mode to cards shows them. model:drawMode itself is left alone.
// assetPath: the asset, relative to the layer; files relative to the layer too.
std::string thumbnailLayerUsda(const std::string& assetPath, const std::string& defaultPrim, bool zUp,
                               const std::string& thumbnailFile, const std::array<std::string, 6>& cardFiles);

// The root prim that holds the drawn geometry (the first component of most instance paths):
// the prim the layer's `over` targets.
std::string rootPrimOf(const scene::Scene& scene);

}  // namespace heliograph::thumbnails
