#include "stages/publish/publish_stage.h"

#include "pipeline/core/atomic_file.h"
#include "pipeline/core/hash.h"
#include "pipeline/core/version.h"
#include "pipeline/engine/field_json.h"
#include "formats/image/image_reader.h"
#include "stages/environment/environment_artifact.h"
#include "formats/scene_codec.h"
#include "stages/publish/asset_layer.h"
#include "stages/publish/environment_thumbnail.h"
#include "stages/publish/output_dir.h"
#include "stages/publish/layers.h"
#include "stages/thumbnails/thumbnail_stage.h"

#include <fmt/format.h>

#include <fstream>

namespace heliograph::publish {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
constexpr const char* kMarker = "publish.json";

}  // namespace

void PublishStage::describe(engine::KeyBuilder& key) const { fieldlist::addToKey(key, p_); }

// A file is still what publish.json recorded: same size, and the same mtime (cheap) or, when
// the mtime moved, the same content hash (so a file corrupted in place is never "in place").
bool unchanged(const fs::path& file, const json& record) {
    std::error_code ec;
    const auto size = fs::file_size(file, ec);
    if (ec || size != record.value("bytes", std::uint64_t(0))) return false;
    const auto mtime = fs::last_write_time(file, ec);
    if (!ec && record.contains("mtime_ns") &&
        std::int64_t(mtime.time_since_epoch().count()) == record["mtime_ns"].get<std::int64_t>())
        return true;
    return record.contains("xxh3") && hashFile(file) == record["xxh3"].get<std::string>();
}

bool PublishStage::upToDate(const std::string& key) const {
    std::ifstream in(sceneDir() / kMarker);
    if (!in) return false;
    json m = json::parse(in, nullptr, false);
    if (m.is_discarded() || m.value("key", "") != key || !m["files"].is_object()) return false;
    for (auto& [name, f] : m["files"].items())
        if (!unchanged(sceneDir() / name, f)) return false;
    return true;
}

engine::Value PublishStage::run(const engine::Inputs& in, engine::StageContext& ctx) const {
    const engine::ArtifactReader& render = *in.artifact(0);
    const engine::ArtifactReader* env = in.artifact(1);
    const engine::ArtifactReader* lut = in.artifact(2);
    const engine::ArtifactReader* video = in.artifact(3);
    const engine::ArtifactReader* pictures = in.artifact(4);
    const engine::ArtifactReader* imported = in.artifact(5);
    // OUT/<stem>/ is replaced only when it holds nothing but an earlier publish.
    checkReplaceable(sceneDir(), kOutputKindPublished, "--out", false);
    fs::create_directories(p_.outDir);
    StagedDirectory staged(sceneDir());
    json files = json::object();
    auto record = [&](const std::string& name) {
        const fs::path f = staged.path() / name;
        std::error_code ec;
        files[name] = {{"bytes", fs::file_size(f)},
                       {"xxh3", hashFile(f)},
                       {"mtime_ns", std::int64_t(fs::last_write_time(f, ec).time_since_epoch().count())}};
    };
    auto put = [&](const std::string& name, const std::vector<std::uint8_t>& bytes) {
        fs::create_directories((staged.path() / name).parent_path());
        writeFileAtomic(staged.path() / name, bytes);
        record(name);
    };
    auto putText = [&](const std::string& name, const std::string& text) {
        put(name, std::vector<std::uint8_t>(text.begin(), text.end()));
    };

    json info = json::parse(render.readText("render.json"));
    // The frames render.json lists (and their EXRs), then the contact sheet.
    for (const auto& f : info.at("frames")) {
        put(f.at("file").get<std::string>(), render.read(f.at("file").get<std::string>()));
        if (f.contains("exr")) put(f["exr"].get<std::string>(), render.read(f["exr"].get<std::string>()));
    }
    put("contact_sheet.png", render.read("contact_sheet.png"));
    if (video)
        for (const auto& f : video->files())
            if (f.starts_with("turntable.")) put(f, video->read(f));

    TurntableLayer t;
    t.assetPath = p_.assetPath;
    if (imported) {
        // A scene OpenUSD cannot open (glTF): the imported scene as a USD layer beside ours.
        AssetLayer asset = assetLayer(scene::decodeScene(imported->read("scene.bin")));
        for (const auto& [name, bytes] : asset.textures) put(name, bytes);
        putText(kAssetLayerFile, asset.text);
        for (const auto& w : asset.warnings) ctx.warn(w);
        t.assetPath = std::string("./") + kAssetLayerFile;
    }
    t.sceneHash = p_.sceneHash;
    t.zUp = info.value("up_axis", "Y") == "Z";
    t.frames = p_.frames;
    t.firstFrame = p_.firstFrame;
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
    t.metersPerUnit = p_.metersPerUnit;
    putText("turntable.usda", turntableUsda(t));

    LightingLayer l;
    l.zUp = t.zUp;
    l.metersPerUnit = t.metersPerUnit;
    l.ambient = p_.ambient;
    l.constantAmbient = env == nullptr;
    // The scene's own DomeLight already lights the referenced asset: a second would double it.
    l.sceneDome = p_.sceneDome;
    if (env && lut) {
        // The products as `bake` writes them (one format and naming rule), and the DomeLight's
        // lat-long radiance.
        environment::writeProducts(staged.path() / "ibl", *env, *lut, false, true, 0.0);
        for (const auto& e : fs::recursive_directory_iterator(staged.path() / "ibl"))
            if (e.is_regular_file()) record(e.path().lexically_relative(staged.path()).generic_string());
        put("ibl/radiance.exr", env->read(environment::kRadianceExrFile));
        json manifest = json::parse(env->readText(environment::kManifestFile));
        l.environment = p_.environment;
        l.sourceHash = p_.sourceHash;
        l.intensity = p_.intensity;
        l.color = p_.color;
        l.rotation = p_.rotation;
        l.specularMipCount = manifest.value("prefiltered_mip_count", 0u);
        auto product = [&](const std::string& name, std::string& file, std::string& hash) {
            file = "./ibl/" + name;
            hash = files["ibl/" + name]["xxh3"].get<std::string>();
        };
        product("radiance.exr", l.radianceFile, l.radianceHash);
        put("ibl/environment.png", environmentThumbnail(image::readImageBytes(
                                       env->read(environment::kRadianceExrFile), "radiance.exr", ".exr")));
        product("environment.ktx2", l.environmentFile, l.environmentHash);
        product("irradiance.ktx2", l.irradianceFile, l.irradianceHash);
        product("prefiltered.ktx2", l.specularFile, l.specularHash);
        product("brdf_lut.ktx2", l.brdfLutFile, l.brdfLutHash);
    }
    putText("lighting.usda", lightingUsda(l));
    if (pictures)
        for (const auto& [name, bytes] : thumbnails::deliveredPictures(*pictures, p_.assetPath)) put(name, bytes);

    // Written last: its presence with this key is what upToDate() trusts.
    writeFileAtomic(staged.path() / kMarker,
                    json({{"heliograph", kVersion}, {"kind", kOutputKindPublished}, {"key", ctx.key}, {"files", files}})
                            .dump(1) +
                        "\n");
    staged.commit();
    return engine::Value::make<json>(json{{"dir", sceneDir().string()}, {"files", files.size()}});
}

}  // namespace heliograph::publish
