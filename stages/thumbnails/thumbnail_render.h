// Rendering the asset's thumbnail and cards (card_views.h) with the turntable's renderer, its
// lighting and its display transform: one square frame-0 view and six card views of a copy of
// the scene with the card cameras added.
#pragma once

#include <array>
#include <functional>
#include <vector>

#include "stages/render/turntable.h"
#include "stages/thumbnails/card_views.h"

namespace heliograph::thumbnails {

struct Picture {
    std::string face;  // "thumbnail", "XPos", ...
    std::uint32_t width = 0, height = 0;
    std::vector<std::uint8_t> srgba8;
};

// settings: the turntable's (lighting, tone mapping, background, MSAA); its size and camera are
// replaced. The thumbnail is thumbSize^2; cards have cardSize on their longer side and a
// transparent background (the box's other cards show through where the asset is not).
// toDisplay: when set, frames keep their linear pixels and it replaces srgba8 (a config file's
// display/view, as the turntable's frames get).
using DisplayStep = std::function<void(render::RenderedFrame&)>;
std::vector<Picture> renderThumbnails(render::TurntableRenderer& renderer, const scene::Scene& scene,
                                      const render::RenderSettings& settings, const EnvironmentPtr& env,
                                      const DisplayStep& toDisplay = {}, std::uint32_t thumbSize = 256,
                                      std::uint32_t cardSize = 256);

}  // namespace heliograph::thumbnails
