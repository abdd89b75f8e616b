#include "stages/thumbnails/thumbnail_render.h"

namespace heliograph::thumbnails {

std::vector<Picture> renderThumbnails(render::TurntableRenderer& renderer, const scene::Scene& original,
                                      const render::RenderSettings& base, const EnvironmentPtr& env,
                                      const DisplayStep& toDisplay, std::uint32_t thumbSize, std::uint32_t cardSize) {
    scene::Scene s = original;
    const auto cards = cardViews(s.worldBounds(), s.upAxis, cardSize);
    for (const auto& c : cards) s.cameras.push_back(c.camera);
    render::RenderSettings rs = base;
    rs.frames = 1;
    rs.spin = render::RenderSettings::Spin::Object;
    // With the card cameras added the scene has several: name the one the turntable used.
    if (rs.camera.empty() && original.cameras.size() == 1) rs.camera = original.cameras.front().name;
    renderer.setScene(s, rs);
    std::vector<Picture> out;
    rs.width = rs.height = thumbSize;
    auto draw = [&](const render::RenderSettings& settings) {
        auto f = renderer.renderFrame(0, settings, env, /*keepLinear=*/bool(toDisplay));
        if (toDisplay) toDisplay(f);
        return f;
    };
    auto f = draw(rs);
    out.push_back({"thumbnail", f.width, f.height, std::move(f.srgba8)});
    for (const auto& c : cards) {
        render::RenderSettings cs = rs;
        cs.camera = c.camera.name;
        cs.width = c.width;
        cs.height = c.height;
        cs.background = render::RenderSettings::Background::Transparent;
        auto card = draw(cs);
        out.push_back({c.face, card.width, card.height, std::move(card.srgba8)});
    }
    return out;
}

}  // namespace heliograph::thumbnails
