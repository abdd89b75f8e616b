#include "stages/environment/environment_stages.h"

#include "formats/image/latlong_loader.h"
#include "formats/ktx2/ktx2_reader.h"
#include "stages/bake/bake_products.h"
#include "pipeline/engine/field_json.h"
#include "stages/bake/baker.h"
#include "stages/environment/bake_settings_fields.h"
#include "stages/environment/environment_artifact.h"

#include <fmt/format.h>

#include <cstring>

namespace heliograph::environment {
using nlohmann::json;
using engine::Value;

namespace {
constexpr int kEnvironmentFormat = 1;  // layout of environment_artifact.h
constexpr int kLutFormat = 1;

std::shared_ptr<bake::Baker> bakerOf(engine::StageContext& ctx) {
    return ctx.gpu->service<bake::Baker>([&] { return std::make_shared<bake::Baker>(ctx.gpu->device(), ctx.gpu->pool()); });
}

const char* lutMethodName(bake::LutMethod m) { return m == bake::LutMethod::Quadrature ? "quadrature" : "sampled"; }

// Every bake module, not a hand-kept list: a new pass's shader must not be missed by the key
// (over-invalidating on an unrelated bake shader change is the safe side).
void addBakeSpirv(engine::KeyBuilder& key) { key.addSpirvPrefix("bake/"); }

}  // namespace

void describeBakeSettings(engine::KeyBuilder& key, const bake::BakeSettings& s) {
    fieldlist::addToKey(key, s, [](bake::SettingKey k) { return k == bake::SettingKey::Environment; });
    key.add("format", kEnvironmentFormat);
}

// --- BrdfLut ----------------------------------------------------------------------------------

void BrdfLutStage::describe(engine::KeyBuilder& key) const {
    fieldlist::addToKey(key, s_, [](bake::SettingKey k) { return k == bake::SettingKey::Lut; });
    key.addSpirv("bake/brdf_lut.comp").add("format", kLutFormat);
}

Value BrdfLutStage::run(const engine::Inputs&, engine::StageContext& ctx) const {
    return Value::of<gpu::Texture>(bakerOf(ctx)->bakeBrdfLut(s_, nullptr));
}

void BrdfLutStage::save(const Value& v, engine::ArtifactWriter& out, engine::StageContext& ctx) const {
    bake::HostTexture host = bakerOf(ctx)->readback(*v.get<gpu::Texture>());
    json params = {{"lut_size", s_.lutSize}, {"lut_samples", s_.lutSamples}, {"lut_method", lutMethodName(s_.lutMethod)}};
    bake::writeLutKtx2(out.dir() / "brdf_lut.ktx2", host, params);
    out.adopt("brdf_lut.ktx2");
}
Value BrdfLutStage::load(const engine::ArtifactReader& in, engine::StageContext& ctx) const {
    ktx2::Texture k = ktx2::decode(in.read("brdf_lut.ktx2"), "brdf_lut.ktx2");
    if (k.vkFormat != 83 || k.width != s_.lutSize || k.height != s_.lutSize || k.levelCount != 1 || k.faceCount != 1)
        throw std::runtime_error("brdf_lut.ktx2 has the wrong shape");
    std::vector<std::uint16_t> rg(k.levels[0].size() / 2);
    std::memcpy(rg.data(), k.levels[0].data(), k.levels[0].size());
    return Value::of<gpu::Texture>(bakerOf(ctx)->uploadBrdfLut(rg, s_.lutSize));
}


// --- the bakes ----------------------------------------------------------------------------------

void EnvironmentBakeStage::save(const Value& v, engine::ArtifactWriter& out, engine::StageContext& ctx) const {
    json info = sourceInfo();
    info["stage"] = name();
    auto env = v.get<Environment>();
    bake::BakePlan plan;
    plan.cubeSize = env->env_cube->desc().width;
    plan.envMips = env->env_cube->desc().mipCount;
    plan.prefilteredMips = env->prefiltered_mip_count;
    info["parameters"] = bake::settingsJson(s_, plan);
    saveEnvironment(*bakerOf(ctx), *env, info, out);
}

Value EnvironmentBakeStage::load(const engine::ArtifactReader& in, engine::StageContext& ctx) const {
    return Value::of<Environment>(loadEnvironment(in, ctx.gpu->device(), *ctx.gpu->pool()));
}

json EnvironmentBakeStage::summarize(const Value& v) const {
    auto env = v.get<Environment>();
    json j = sourceInfo();
    j["cube_size"] = env->env_cube->desc().width;
    j["prefiltered_mip_count"] = env->prefiltered_mip_count;
    return j;
}

void LoadEnvironmentStage::describe(engine::KeyBuilder& key) const {
    key.add("content", hash_).add("tint", fmt::format("{:.9g},{:.9g},{:.9g}", tint_.x, tint_.y, tint_.z));
    describeBakeSettings(key, s_);
    addBakeSpirv(key);
}

json LoadEnvironmentStage::sourceInfo() const {
    return {{"type", "latlong"}, {"file", path_.filename().string()}, {"content_hash", hash_},
            {"tint", {tint_.x, tint_.y, tint_.z}}};
}

Value LoadEnvironmentStage::run(const engine::Inputs&, engine::StageContext& ctx) const {
    image::LatLongImage img = image::loadLatLong(path_);
    if (img.repairs.total())
        ctx.warn(fmt::format("{}: replaced {} bad pixel values (NaN, Inf or negative)", path_.filename().string(),
                             img.repairs.total()));
    if (tint_ != glm::vec3(1.0f)) {
        auto& px = img.image.pixels;
        for (std::size_t i = 0; i + 3 < px.size(); i += 4) px[i] *= tint_.x, px[i + 1] *= tint_.y, px[i + 2] *= tint_.z;
    }
    auto r = bakerOf(ctx)->bakeLatLong(img.image.pixels.data(), std::uint32_t(img.image.width),
                                       std::uint32_t(img.image.height), s_, nullptr, path_.string());
    return Value::of<Environment>(r.environment);
}

void SkyLightStage::describe(engine::KeyBuilder& key) const {
    key.add("sky", sky_.canonical());
    describeBakeSettings(key, s_);
    addBakeSpirv(key);
    key.addSpirv("bake/sky.comp");
}

json SkyLightStage::sourceInfo() const { return {{"type", "sky"}, {"sky", sky_.canonical()}}; }

Value SkyLightStage::run(const engine::Inputs&, engine::StageContext& ctx) const {
    return Value::of<Environment>(bakerOf(ctx)->bakeSky(sky_, s_, nullptr).environment);
}

void SkyTextureStage::describe(engine::KeyBuilder& key) const {
    key.add("sky", sky_.canonical()).add("height", height_).addSpirv("bake/sky.comp");
}

Value SkyTextureStage::run(const engine::Inputs&, engine::StageContext& ctx) const {
    return Value::of<gpu::Texture>(bakerOf(ctx)->generateSky(sky_, height_, nullptr));
}

void IblEnvironmentStage::describe(engine::KeyBuilder& key) const {
    describeBakeSettings(key, s_);
    addBakeSpirv(key);
}

json IblEnvironmentStage::sourceInfo() const { return {{"type", "texture"}}; }

Value IblEnvironmentStage::run(const engine::Inputs& in, engine::StageContext& ctx) const {
    return Value::of<Environment>(bakerOf(ctx)->bakeTexture(in.get<gpu::Texture>(0), s_, nullptr, "IblEnvironment").environment);
}

Value LightProbeStage::run(const engine::Inputs& in, engine::StageContext&) const {
    auto env = std::make_shared<Environment>(*in.get<Environment>(0));
    env->brdf_lut = in.get<gpu::Texture>(1);
    env->intensity = intensity_;
    return Value::of<Environment>(std::move(env));
}

}  // namespace heliograph::environment
