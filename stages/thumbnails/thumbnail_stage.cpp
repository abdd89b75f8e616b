#include "stages/thumbnails/thumbnail_stage.h"

#include "formats/colour/display_transform.h"
#include "formats/colour/texture_spaces.h"
#include "formats/image/image_writers.h"
#include "stages/thumbnails/card_views.h"
#include "stages/thumbnails/thumbnail_render.h"

namespace heliograph::thumbnails {
using engine::Value;
using nlohmann::json;

std::string pictureFile(const std::string& name, const std::string& face) {
    return face == "thumbnail" ? "thumbnails/" + name + ".png" : "cards/" + name + "_" + face + ".png";
}

void RenderThumbnailsStage::describe(engine::KeyBuilder& key) const {
    engine::KeyBuilder look;
    look_->describe(look);
    key.add("look", look.hash()).add("name", name_).add("thumbnail_size", 256).add("card_size", 256);
}

Value RenderThumbnailsStage::run(const engine::Inputs& in, engine::StageContext& ctx) const {
    auto scene = in.get<scene::Scene>(0);
    auto env = in.get<Environment>(1);
    auto renderer = ctx.gpu->service<render::TurntableRenderer>(
        [&] { return std::make_shared<render::TurntableRenderer>(ctx.gpu->device(), ctx.gpu->pool()); });
    scene::Scene s = *scene;
    if (colour::declaresColourSpace(s))
        for (const auto& w : colour::resolveTextureSpaces(s, display_.config).warnings) ctx.warn(w);
    DisplayStep step;
    if (!display_.builtin())
        step = [&](render::RenderedFrame& f) {
            f.srgba8 = colour::encodeDisplay(f.linearRgba.data(), std::size_t(f.width) * f.height,
                                             look_->settings().exposure, display_);
        };
    ThumbnailSet set;
    set.name = name_;
    set.rootPrim = rootPrimOf(s);
    set.zUp = s.upAxis == scene::UpAxis::Z;
    for (auto& p : renderThumbnails(*renderer, s, look_->settings(), env, step))
        set.pngs.emplace_back(pictureFile(name_, p.face), image::encodePng(p.srgba8, int(p.width), int(p.height), 4));
    return Value::make<ThumbnailSet>(std::move(set));
}

void RenderThumbnailsStage::save(const Value& v, engine::ArtifactWriter& out, engine::StageContext&) const {
    auto set = v.get<ThumbnailSet>();
    json files = json::array();
    for (const auto& [file, png] : set->pngs) {
        out.write(file, png);
        files.push_back(file);
    }
    out.write("thumbnails.json", json({{"name", set->name},
                                       {"root_prim", set->rootPrim},
                                       {"up_axis", set->zUp ? "Z" : "Y"},
                                       {"files", files}})
                                         .dump(1) +
                                     "\n");
}

Value RenderThumbnailsStage::load(const engine::ArtifactReader& in, engine::StageContext&) const {
    ThumbnailSet set;  // consumers copy the files through an artifact pin
    set.name = json::parse(in.readText("thumbnails.json")).value("name", "");
    return Value::make<ThumbnailSet>(std::move(set));
}

std::vector<std::pair<std::string, std::vector<std::uint8_t>>> deliveredPictures(const engine::ArtifactReader& entry,
                                                                                  const std::string& assetPath) {
    const json set = json::parse(entry.readText("thumbnails.json"));
    const std::string name = set.value("name", "");
    std::vector<std::pair<std::string, std::vector<std::uint8_t>>> out;
    for (const auto& f : set.at("files")) out.emplace_back(f.get<std::string>(), entry.read(f.get<std::string>()));
    std::array<std::string, 6> cards;
    for (std::size_t i = 0; i < 6; ++i) cards[i] = "./" + pictureFile(name, kCardFaces[i]);
    const std::string layer = thumbnailLayerUsda(assetPath, set.value("root_prim", ""), set.value("up_axis", "Y") == "Z",
                                                 "./" + pictureFile(name, "thumbnail"), cards);
    out.emplace_back(name + "_thumbnail.usda", std::vector<std::uint8_t>(layer.begin(), layer.end()));
    return out;
}

}  // namespace heliograph::thumbnails
