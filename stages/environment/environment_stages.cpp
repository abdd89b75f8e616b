#include "stages/environment/environment_stages.h"

#include "formats/image/latlong_loader.h"
#include "formats/ktx2/ktx2_reader.h"
#include "stages/bake/bake_products.h"
#include "pipeline/engine/field_json.h"
#include "stages/bake/baker.h"
#include "stages/environment/bake_settings_fields.h"
#include "stages/environment/environment_artifact.h"

#include "stages/bake/error_estimate.h"

#include <fmt/format.h>

#include <chrono>
#include <cstring>
#include <future>

namespace heliograph::environment {
namespace fs = std::filesystem;
using nlohmann::json;
using engine::Value;

namespace {
constexpr int kEnvironmentFormat = 2;  // layout of environment_artifact.h; 2: bake.json, the bake record
constexpr int kLutFormat = 2;  // 2: bake.json, the bake record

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
    bake::PassTiming timing;
    auto lut = bakerOf(ctx)->bakeBrdfLut(s_, &timing);
    if (ctx.output)
        ctx.output->write(kBakeRecordFile, json({{"device", bake::deviceJson(*ctx.gpu->device())},
                                                 {"passes", {{{"pass", timing.name}, {"gpu_ms", timing.gpuMs},
                                                              {"wall_ms", timing.wallMs}}}}})
                                               .dump(1));
    return Value::of<gpu::Texture>(std::move(lut));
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

void EnvironmentBakeStage::describeOptions(engine::KeyBuilder& key) const {
    if (o_.radianceScale != 1.0f) key.add("radiance_scale", double(o_.radianceScale));
    if (o_.errorTexels) key.add("error_texels", o_.errorTexels);
}

bake::BakeSettings EnvironmentBakeStage::bakeSettings() const {
    bake::BakeSettings s = s_;
    s.intensity = o_.radianceScale;
    return s;
}

void EnvironmentBakeStage::recordBake(engine::StageContext& ctx, const bake::BakeResult& r, json source,
                                      const json& plan, bake::reference::LatLong hostSource) const {
    if (!ctx.output) return;
    json passes = json::array();
    for (const auto& p : r.passes) passes.push_back({{"pass", p.name}, {"gpu_ms", p.gpuMs}, {"wall_ms", p.wallMs}});
    json record = {{"stage", name()},
                   {"source", std::move(source)},
                   {"parameters", bake::settingsJson(bakeSettings(), r.plan)},
                   {"plan",
                    {{"cube_size", r.plan.cubeSize},
                     {"environment_mips", r.plan.envMips},
                     {"prefiltered_mips", r.plan.prefilteredMips},
                     {"subsamples", r.plan.subsamples}}},
                   {"device", bake::deviceJson(*ctx.gpu->device())},
                   {"passes", passes}};
    for (const auto& [k, v] : plan.items()) record["plan"][k] = v;
    if (o_.errorTexels) {
        auto start = std::chrono::steady_clock::now();
        const bake::Baker& baker = *bakerOf(ctx);
        bake::reference::LatLong ll = std::move(hostSource);
        if (ll.rgba.empty()) {
            bake::HostTexture src = baker.readback(*r.source);
            ll = {src.width, src.height, std::move(src.levels[0])};
        }
        // A 256-wide reference: 1.4 degree pixels resolve even the r = 0.25 lobe (7 degrees) and
        // cost a quarter of a 512-wide one.
        auto errors = bake::estimateErrors(baker, r, bakeSettings(), ll, o_.errorTexels, 256);
        record["error_estimate"] = bake::errorsJson(errors, 256);
        record["error_estimate"]["wall_ms"] =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    }
    ctx.output->write(kBakeRecordFile, record.dump(1));
}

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
    describeOptions(key);
    addBakeSpirv(key);
}

json LoadEnvironmentStage::sourceInfo() const {
    return {{"type", "latlong"}, {"file", path_.filename().string()}, {"content_hash", hash_},
            {"tint", {tint_.x, tint_.y, tint_.z}}};
}

namespace {

// The cube size and host reduction of a lat-long (bake::planSource) against the GPU memory left.
bake::SourcePlan planLatLong(const bake::Baker& baker, const bake::BakeSettings& s, const image::ImageHeader& header) {
    const gpu::TexturePool& pool = baker.pool();
    const std::uint64_t free = pool.budget() - std::min(pool.budget(), pool.bytesInUse());
    return bake::planSource(s, std::uint32_t(header.width), std::uint32_t(header.height),
                            image::latLongReductionLimit(header), free);
}

json planJson(const bake::SourcePlan& plan, const bake::BakeSettings& s, const bake::Baker& baker) {
    json j = {{"cube_size_from", s.cubeSize           ? "--cube-size"
                                 : plan.budgetLimited ? "device budget"
                                                      : "source height"},
              {"source_reduction", plan.reduction},
              {"baked_width", plan.width},
              {"baked_height", plan.height}};
    if (plan.budgetLimited) j["budget_mib"] = baker.pool().budget() / 1048576.0;
    return j;
}

}  // namespace

Value LoadEnvironmentStage::run(const engine::Inputs&, engine::StageContext& ctx) const {
    // Decoding the pixels and starting the device with its bake pipelines (shader compiles on
    // a GPU driver; llvmpipe compiles at the first dispatch instead) do not depend on each other:
    // the decode runs on a second thread meanwhile, once the header has passed every check that
    // needs no pixel (a bad file starts no device). A source taller than kLargestUnreducedHeight
    // may be reduced on the way in by a factor that depends on the device's memory budget, so
    // its decode waits for the device.
    image::LatLongFile file = image::openLatLong(path_);
    const image::ImageHeader header = file.in.header();
    const bool mayReduce = std::uint32_t(header.height) > bake::kLargestUnreducedHeight;
    std::promise<std::uint32_t> reduction;
    if (!mayReduce) reduction.set_value(1);
    auto decoding = std::async(std::launch::async, [file = std::move(file), factor = reduction.get_future()]() mutable {
        return image::readLatLongReduced(std::move(file), factor.get());
    });
    std::shared_ptr<bake::Baker> baker;
    bake::SourcePlan plan;
    try {
        baker = bakerOf(ctx);
        plan = planLatLong(*baker, bakeSettings(), header);
    } catch (...) {
        if (mayReduce) reduction.set_exception(std::current_exception());
        throw;
    }
    if (mayReduce) reduction.set_value(plan.reduction);
    image::LatLongImage img = decoding.get();
    const image::PixelRepairs rep = img.repairs;
    if (rep.total())
        ctx.warn(fmt::format("{}: replaced {} bad pixel values (NaN {}, +Inf {}, -Inf {}, negative {})", path_.string(),
                             rep.total(), rep.nan, rep.posInf, rep.negInf, rep.negative));
    if (tint_ != glm::vec3(1.0f)) {
        auto& px = img.image.pixels;
        for (std::size_t i = 0; i + 3 < px.size(); i += 4) px[i] *= tint_.x, px[i + 1] *= tint_.y, px[i + 2] *= tint_.z;
    }
    bake::BakeSettings settings = bakeSettings();
    settings.cubeSize = plan.cubeSize;
    auto r = baker->bakeLatLong(img.image.pixels.data(), std::uint32_t(img.image.width),
                                std::uint32_t(img.image.height), settings, nullptr, path_.string());
    // The error estimate reads the host copy: the device's (only pass 1 samples it) goes now,
    // before the estimate's readbacks. A large one leaves the pool's free list too (where it
    // would pin its memory for the rest of the process); a small one stays for reuse.
    const bool largeSource = r.source && r.source->byteSize() >= (64ull << 20);
    r.source.reset();
    if (largeSource) baker->pool().trim();
    bake::reference::LatLong host;
    if (o_.errorTexels)
        host = {std::uint32_t(img.image.width), std::uint32_t(img.image.height), std::move(img.image.pixels)};
    img = {};
    recordBake(ctx, r,
               {{"type", "latlong"},
                {"path", fs::absolute(path_).lexically_normal().string()},
                {"content_hash", hash_},
                {"width", header.width},
                {"height", header.height},
                {"repairs", bake::repairsJson(rep)}},
               planJson(plan, bakeSettings(), *baker), std::move(host));
    return Value::of<Environment>(r.environment);
}

void SkyLightStage::describe(engine::KeyBuilder& key) const {
    key.add("sky", sky_.canonical());
    describeBakeSettings(key, s_);
    describeOptions(key);
    addBakeSpirv(key);
    key.addSpirv("bake/sky.comp");
}

json SkyLightStage::sourceInfo() const { return {{"type", "sky"}, {"sky", sky_.canonical()}}; }

Value SkyLightStage::run(const engine::Inputs&, engine::StageContext& ctx) const {
    auto r = bakerOf(ctx)->bakeSky(sky_, bakeSettings(), nullptr);
    recordBake(ctx, r,
               {{"type", "sky"}, {"sky", sky_.canonical()}, {"width", 4 * r.plan.cubeSize}, {"height", 2 * r.plan.cubeSize}});
    return Value::of<Environment>(r.environment);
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
