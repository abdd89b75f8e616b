#include "stages/publish/publish_stage.h"

#include "pipeline/core/atomic_file.h"
#include "pipeline/core/hash.h"
#include "pipeline/engine/field_json.h"
#include "formats/image/image_reader.h"
#include "stages/publish/environment_thumbnail.h"
#include "stages/publish/layers.h"

#include <fmt/format.h>

#include <fstream>

namespace heliograph::publish {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
constexpr const char* kMarker = "publish.json";

}  // namespace

void PublishStage::describe(engine::KeyBuilder& key) const { fieldlist::addToKey(key, p_); }

bool PublishStage::upToDate(const std::string& key) const {
    std::ifstream in(sceneDir() / kMarker);
    if (!in) return false;
    json m = json::parse(in, nullptr, false);
    if (m.is_discarded() || m.value("key", "") != key || !m["files"].is_object()) return false;
    std::error_code ec;
    for (auto& [name, f] : m["files"].items()) {
        auto size = fs::file_size(sceneDir() / name, ec);
        if (ec || size != f.value("bytes", std::uint64_t(0))) return false;
    }
    return true;
}

engine::Value PublishStage::run(const engine::Inputs& in, engine::StageContext& ctx) const {
    const engine::ArtifactReader& render = *in.artifact(0);
    const engine::ArtifactReader* env = in.artifact(1);
    const engine::ArtifactReader* lut = in.artifact(2);
    const engine::ArtifactReader* video = in.artifact(3);
    fs::create_directories(p_.outDir);
    StagedDirectory staged(sceneDir());
    json files = json::object();
    auto put = [&](const std::string& name, const std::vector<std::uint8_t>& bytes) {
        fs::create_directories((staged.path() / name).parent_path());
        writeFileAtomic(staged.path() / name, bytes);
        files[name] = {{"bytes", bytes.size()}, {"xxh3", hashBytes(bytes)}};
    };
    auto putText = [&](const std::string& name, const std::string& text) {
        put(name, std::vector<std::uint8_t>(text.begin(), text.end()));
    };

    json info = json::parse(render.readText("render.json"));
    for (const auto& f : render.files())
        if (f.starts_with("frames/") || f == "contact_sheet.png") put(f, render.read(f));
    if (video)
        for (const auto& f : video->files())
            if (f.starts_with("turntable.")) put(f, video->read(f));

    TurntableLayer t;
    t.assetPath = p_.assetPath;
    t.sceneHash = p_.sceneHash;
    t.zUp = info.value("up_axis", "Y") == "Z";
    t.frames = p_.frames;
    t.framesPerSecond = p_.framesPerSecond;
    auto pivot = info["pivot"];
    t.pivot = {pivot[0].get<double>(), pivot[1].get<double>(), pivot[2].get<double>()};
    const auto& cam = info["camera"];
    for (int i = 0; i < 16; ++i) t.cameraEyeToWorld[i] = cam["eye_to_world_column_major"][i].get<double>();
    t.verticalFov = cam.value("vertical_fov", 0.5);
    t.nearClip = cam.value("near", 0.01);
    t.farClip = cam.value("far", 100.0);
    const auto& rs = info["settings"];
    t.aspect = double(rs.value("width", 1)) / double(std::max(1, rs.value("height", 1)));
    putText("turntable.usda", turntableUsda(t));

    LightingLayer l;
    l.zUp = t.zUp;
    l.ambient = p_.ambient;
    l.constantAmbient = env == nullptr;
    if (env) {
        json manifest = json::parse(env->readText("environment.json"));
        l.environment = p_.environment;
        l.sourceHash = p_.sourceHash;
        l.intensity = p_.intensity;
        l.color = p_.color;
        l.rotation = p_.rotation;
        l.specularMipCount = manifest.value("prefiltered_mip_count", 0u);
        auto copy = [&](const std::string& name, std::string& file, std::string& hash) {
            put("ibl/" + name, env->read(name));
            file = "./ibl/" + name;
            hash = env->fileHash(name);
        };
        copy("radiance.exr", l.radianceFile, l.radianceHash);
        const auto radiance = env->read("radiance.exr");
        put("ibl/environment.png", environmentThumbnail(image::readImageBytes(radiance, "radiance.exr", ".exr")));
        copy("env_cube.ktx2", l.environmentFile, l.environmentHash);
        copy("irradiance.ktx2", l.irradianceFile, l.irradianceHash);
        copy("prefiltered.ktx2", l.specularFile, l.specularHash);
        put("ibl/environment.json", env->read("environment.json"));
        if (lut) {
            put("ibl/brdf_lut.ktx2", lut->read("brdf_lut.ktx2"));
            l.brdfLutFile = "./ibl/brdf_lut.ktx2";
            l.brdfLutHash = lut->fileHash("brdf_lut.ktx2");
        }
    }
    putText("lighting.usda", lightingUsda(l));

    // Written last: its presence with this key is what upToDate() trusts.
    writeFileAtomic(staged.path() / kMarker, json({{"key", ctx.key}, {"files", files}}).dump(1) + "\n");
    staged.commit();
    return engine::Value::make<json>(json{{"dir", sceneDir().string()}, {"files", files.size()}});
}

}  // namespace heliograph::publish
