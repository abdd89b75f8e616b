#include "pipeline/turntable/turntable_run.h"

#include "pipeline/core/error.h"
#include "pipeline/engine/executor.h"
#include "pipeline/turntable/discovery.h"
#include "pipeline/turntable/turntable_config.h"
#include "stages/bake/lut_cache.h"
#include "stages/bake/sky_params.h"
#include "stages/environment/environment_stages.h"
#include "stages/import/import_stage.h"
#include "stages/publish/publish_stage.h"
#include "stages/publish/run_report.h"
#include "stages/render/render_scene_stage.h"
#include "stages/subdivide/refine.h"
#include "stages/subdivide/subdivide_stage.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <map>
#include <set>

namespace heliograph::turntable {
namespace fs = std::filesystem;
using engine::NodeId;
using nlohmann::json;

namespace {

// A stage instance the planner left out, with the reason (reported beside the graph's nodes).
struct LeftOut {
    std::string stage;
    engine::NodeLabels labels;
    std::string reason;
};

struct SceneWork {
    DiscoveredScene found;
    std::string sceneHash;
    NodeId import = 0;
    json facts;               // null when the import failed
    std::string importError;  // set when facts is null
    bool importInputError = false;
    EnvironmentSpec env;
    std::string envName;  // "studio.hdr", "SkyLight", "" = constant ambient
    std::string envSourceHash;
    std::optional<NodeId> bake, lut, probe;
    NodeId publish = 0;
    bool planned = false;
    std::string planError;
};

std::string envIdentity(const EnvironmentSpec& e, const std::string& hash) {
    if (e.kind == EnvironmentSpec::Kind::File) return "file:" + hash;
    if (e.kind == EnvironmentSpec::Kind::Sky) return "sky:" + e.sky;
    return "";
}

// The environment a scene is lit by: --env > DomeLight > heliograph.json > constant ambient.
EnvironmentSpec resolveEnvironment(const TurntableOptions& o, const TurntableConfig& c, const json& facts,
                                   const fs::path& scenePath) {
    EnvironmentSpec e;
    if (!o.env.empty()) {
        e.kind = EnvironmentSpec::Kind::File;
        e.file = fs::absolute(o.env).lexically_normal();
        e.origin = "--env";
        return e;
    }
    const json& dome = facts["dome"];
    if (dome.is_object()) {
        const float scale = dome.value("intensity", 1.0f) * std::exp2(dome.value("exposure", 0.0f));
        auto col = dome["color"];
        glm::vec3 color{col[0].get<float>(), col[1].get<float>(), col[2].get<float>()};
        std::string name = dome.value("name", "");
        if (dome.value("file", "").empty()) {
            // A dome of one colour is a constant ambient of that colour.
            e.kind = EnvironmentSpec::Kind::None;
            e.color = color * scale;
            e.origin = "DomeLight <" + name + "> without a texture";
            return e;
        }
        e.kind = EnvironmentSpec::Kind::File;
        e.file = fs::path(dome["file"].get<std::string>());
        if (!fs::exists(e.file))
            throw InputError(scenePath.string(), "DomeLight <" + name + "> names " + e.file.string() + ", which does not exist");
        e.intensity = scale;
        e.color = color;
        for (int i = 0; i < 9; ++i) e.rotation[i] = dome["rotation"][i].get<double>();
        e.origin = "DomeLight <" + name + ">";
        return e;
    }
    if (c.environment.kind != EnvironmentSpec::Kind::None) return c.environment;
    e.origin = "no DomeLight, no --env, no default in heliograph.json";
    return e;
}

std::string relativeTo(const fs::path& target, const fs::path& base) {
    fs::path r = fs::absolute(target).lexically_normal().lexically_relative(fs::absolute(base).lexically_normal());
    return r.empty() ? fs::absolute(target).string() : r.generic_string();
}

glm::mat3 rotationMatrix(const std::array<double, 9>& r) {
    glm::mat3 m(1.0f);
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) m[col][row] = float(r[3 * row + col]);
    return m;
}

}  // namespace

TurntableResult runTurntables(const TurntableOptions& o) {
    const auto wallStart = std::chrono::steady_clock::now();
    TurntableConfig config = loadTurntableConfig(o.dir);
    if (o.frames) {
        if (*o.frames == 0) throw InputError("--frames", "must be at least 1");
        config.frames = *o.frames;
    }
    if (o.size) std::tie(config.width, config.height) = parseSize(*o.size, "--size");
    if (o.complexity) config.complexity = *o.complexity;
    if (o.cubeSize) config.bake.cubeSize = *o.cubeSize;
    const int level = [&] {
        try {
            return subdivide::complexityLevel(config.complexity);
        } catch (const InputError&) {
            throw InputError("--complexity", "must be low, medium, high or veryhigh, not '" + config.complexity + "'");
        }
    }();
    if (!o.env.empty() && !fs::is_regular_file(o.env)) throw InputError(o.env.string(), "--env: no such file");

    const fs::path cacheDir = o.cache.empty() ? bake::defaultCacheDir() : o.cache;
    engine::ArtifactCache cache(cacheDir);
    if (!o.plan) cache.cleanStaleTemps();
    engine::FileIndex index(cacheDir / "file-index.json");
    Discovery found = discoverScenes(o.dir, index, o.out);

    engine::Graph graph;
    engine::GpuContext gpu(o.device);
    engine::ExecutorOptions eo;
    eo.jobs = std::max(1, o.jobs);
    eo.readOnly = o.plan;
    eo.progress = o.progress;

    // Phase 1: import every scene, or read its summary from the cache (CPU, in parallel).
    std::vector<SceneWork> work;
    for (const auto& s : found.scenes) {
        SceneWork w;
        w.found = s;
        std::vector<std::pair<std::string, std::string>> layers;
        for (const auto& [rel, abs] : s.layers) layers.emplace_back(rel, index.hash(abs));
        for (const auto& m : s.missing) layers.emplace_back(m, "missing");
        w.sceneHash = index.hash(s.path);
        w.import = graph.add(std::make_shared<import::ImportStage>(s.path, layers), {}, {{"scene", {s.stem}}});
        work.push_back(std::move(w));
    }
    engine::Executor ex(graph, cache, gpu, eo);
    engine::Executor::parallelFor(work.size(), eo.jobs, [&](std::size_t i) {
        try {
            work[i].facts = ex.summary(work[i].import);
        } catch (const InputError& e) {
            work[i].importError = e.what();
            work[i].importInputError = true;
        } catch (const std::exception& e) {
            work[i].importError = e.what();
        }
    });

    // Phase 2a: environments, and which of them some consumer reads the irradiance of.
    std::map<std::string, bool> irradianceWanted;
    for (auto& w : work) {
        if (w.facts.is_null()) continue;
        try {
            w.env = resolveEnvironment(o, config, w.facts, w.found.path);
            if (w.env.kind == EnvironmentSpec::Kind::File) {
                w.envSourceHash = index.hash(w.env.file);
                w.envName = w.env.file.filename().string();
            } else if (w.env.kind == EnvironmentSpec::Kind::Sky) {
                w.envSourceHash = engine::hashText(w.env.sky);
                w.envName = "SkyLight";
            }
            bool& want = irradianceWanted[envIdentity(w.env, w.envSourceHash)];
            want = want || w.facts["needs"].value("irradiance", true);
        } catch (const InputError& e) {
            w.planError = e.what();
        }
    }

    // Phase 2b: the rest of each scene's graph.
    std::vector<NodeId> sinks;
    std::vector<LeftOut> leftOut;
    auto leaveOut = [&](std::string stage, engine::NodeLabels labels, std::string reason) {
        leftOut.push_back({std::move(stage), std::move(labels), std::move(reason)});
    };
    for (auto& w : work) {
        if (w.facts.is_null() || !w.planError.empty()) continue;
        const std::string& stem = w.found.stem;
        const json& needs = w.facts["needs"];
        const engine::NodeLabels mine{{"scene", {stem}}};
        const engine::NodeLabels mineLit{{"scene", {stem}}, {"environment", {w.envName}}};
        const bool hasEnv = w.env.kind != EnvironmentSpec::Kind::None;
        if (hasEnv) {
            bake::BakeSettings bs = config.bake;
            const std::string id = envIdentity(w.env, w.envSourceHash);
            if (!irradianceWanted[id]) {
                // No consumer reads it; the Baker has no switch to skip the pass, so it runs at 1x1.
                bs.irradianceSize = 1;
                bs.irradianceSourceSize = 8;
                leaveOut("IrradiancePass", mineLit,
                               "every material is fully metallic (in every scene lit by " + w.envName +
                                   "): the irradiance cube is reduced to 1x1 and never read");
            }
            std::shared_ptr<engine::Stage> bakeStage;
            if (w.env.kind == EnvironmentSpec::Kind::File)
                bakeStage = std::make_shared<environment::LoadEnvironmentStage>(w.env.file, w.envSourceHash, bs);
            else
                bakeStage = std::make_shared<environment::SkyLightStage>(bake::parseSkyParams(w.env.sky), bs);
            w.bake = graph.add(bakeStage, {}, mineLit);
            w.lut = graph.add(std::make_shared<environment::BrdfLutStage>(config.bake), {}, mine);
            w.probe = graph.add(std::make_shared<environment::LightProbeStage>(w.env.intensity), {w.bake, w.lut},
                                mineLit);
        } else {
            leaveOut("Bake", mine,
                           "constant ambient (" + w.env.origin + "): no LoadEnvironment, SkyLight, BrdfLut or "
                           "LightProbe");
        }

        // The scene pin: refined when some mesh subdivides.
        const bool normalMaps = needs.value("normal_maps", false);
        NodeId scenePin = w.import;
        if (!w.facts["subdivide"].empty()) {
            scenePin = graph.add(std::make_shared<subdivide::SubdivideStage>(level, normalMaps), {w.import}, mine);
        } else {
            leaveOut("Subdivide", mine, "no mesh subdivides (every mesh has scheme none): OpenSubdiv is not run");
        }
        if (!normalMaps) leaveOut("Tangents", mine, "no material has a normal map: no tangents are computed");
        if (!needs.value("textures", false))
            leaveOut("DecodeTextures", mine, "no material references a texture: nothing is decoded");

        render::RenderSettings rs = config.render;
        rs.width = config.width;
        rs.height = config.height;
        rs.frames = config.frames;
        rs.complexity = 0;  // Subdivide already refined; the renderer only triangulates
        const bool sceneLights = needs.value("direct_lights", false);
        rs.keyLight = config.keyLight == "on" || (config.keyLight == "auto" && !hasEnv && !sceneLights);
        const bool shadow = needs.value("shadow_pass", false) || rs.keyLight;
        rs.shadows = shadow;
        if (!shadow)
            leaveOut("ShadowPass", mine,
                           sceneLights ? "no distant light to cast a shadow map"
                                       : "no direct light (the scene has none and the key light is off: it is lit by " +
                                             w.envName + ")");
        if (hasEnv) {
            rs.environmentRotation = rotationMatrix(w.env.rotation);
            rs.environmentTint = w.env.color;
        } else if (w.env.color != glm::vec3(1.0f)) {
            rs.ambient = w.env.color;
        }
        std::vector<std::pair<std::string, std::string>> textures;
        for (const auto& t : w.facts["textures"]) {
            std::string p = t.get<std::string>();
            std::error_code ec;
            textures.emplace_back(p, fs::is_regular_file(p, ec) ? index.hash(p) : "missing");
        }
        NodeId renderNode = graph.add(std::make_shared<render::RenderSceneStage>(rs, textures, config.sheet),
                                      {scenePin, w.probe}, mine);

        publish::PublishParams pp;
        pp.outDir = o.out;
        pp.stem = stem;
        pp.assetPath = relativeTo(w.found.path, o.out / stem);
        pp.sceneHash = w.sceneHash;
        pp.frames = config.frames;
        pp.framesPerSecond = config.fps;
        pp.environment = w.envName;
        pp.sourceHash = w.envSourceHash;
        pp.intensity = w.env.intensity;
        pp.color = w.env.color;
        pp.rotation = w.env.rotation;
        pp.ambient = rs.ambient;
        w.publish = graph.add(std::make_shared<publish::PublishStage>(pp), {renderNode, w.bake, w.lut}, mine);
        w.planned = true;
        sinks.push_back(w.publish);
    }

    if (o.progress) o.progress->setTotal(graph.size());
    if (o.plan) ex.predict(sinks);
    else ex.runSinks(sinks);
    if (o.progress) o.progress->done();

    // The report.
    json stages = ex.report();
    for (const auto& l : leftOut) {
        json j = {{"stage", l.stage}};
        for (const auto& [group, names] : l.labels)
            if (!names.empty() && !names[0].empty()) j[group] = names[0];
        j["status"] = "left-out";
        j["reason"] = l.reason;
        j["seconds"] = 0.0;
        stages.push_back(std::move(j));
    }
    json scenes = json::array();
    int ok = 0, failed = 0;
    bool allInput = true;
    for (const auto& w : work) {
        json s = {{"stem", w.found.stem}, {"file", relativeTo(w.found.path, o.dir)}};
        std::string error;
        bool input = true;
        if (!w.importError.empty()) error = w.importError, input = w.importInputError;
        else if (!w.planError.empty()) error = w.planError;
        else if (!o.plan) {
            auto r = ex.record(w.publish);
            if (r.status == engine::Status::Failed) error = r.error, input = r.inputError;
        }
        if (w.env.kind != EnvironmentSpec::Kind::None || !w.facts.is_null()) {
            s["environment"] = w.envName.empty() ? "constant ambient" : w.envName;
            s["environment_origin"] = w.env.origin;
        }
        if (error.empty()) {
            s["status"] = o.plan ? "planned" : "ok";
            if (!o.plan) s["output"] = (o.out / w.found.stem).string();
            ++ok;
        } else {
            s["status"] = "failed";
            s["error"] = error;
            ++failed;
            allInput = allInput && input;
        }
        scenes.push_back(std::move(s));
    }
    json notScenes = json::array();
    for (const auto& n : found.others) notScenes.push_back({{"file", relativeTo(n.path, o.dir)}, {"reason", n.reason}});
    for (const auto& w : work)
        for (const auto& m : w.found.missing)
            notScenes.push_back({{"file", m}, {"reason", "referenced by " + w.found.stem + " but missing"}});
    std::map<std::string, int> counts;
    for (const auto& st : stages) ++counts[st["status"].get<std::string>()];

    json report = {
        {"heliograph", "0.1.0"},
        {"command", o.plan ? "plan" : "run"},
        {"dir", o.dir.string()},
        {"out", o.out.string()},
        {"cache", cacheDir.string()},
        {"jobs", eo.jobs},
        {"settings", {{"frames", config.frames}, {"size", fmt::format("{}x{}", config.width, config.height)},
                      {"complexity", config.complexity}, {"cube_size", config.bake.cubeSize},
                      {"lut_size", config.bake.lutSize}}},
        {"scenes", scenes},
        {"not_scenes", notScenes},
        {"stages", stages},
        {"summary", {{"scenes", work.size()}, {"scenes_ok", ok}, {"scenes_failed", failed},
                     {"ran", counts["ran"]}, {"cached", counts["cached"]}, {"left_out", counts["left-out"]},
                     {"failed", counts["failed"]}}},
        {"gpu_device_created", gpu.created()},
        {"files_hashed", index.hashed()},
        {"files_reused", index.reused()},
    };
    if (gpu.created()) report["device"] = gpu.device()->info().name;
    report["wall_seconds"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    if (!o.plan) {
        index.save();
        publish::writeRunReport(o.out, report);
        publish::writeIndexHtml(o.out, report);
    }
    TurntableResult result;
    result.report = std::move(report);
    result.exitStatus = failed == 0 ? 0 : allInput ? 2 : 1;
    return result;
}

namespace {
std::string who(const json& st) {
    std::string w = st.value("environment", "");
    std::string sc = st.value("scene", "");
    if (st.contains("scenes")) sc = fmt::format("{} scenes", st["scenes"].size());
    if (!w.empty() && !sc.empty()) return w + " (" + sc + ")";
    return w.empty() ? sc : w;
}
}  // namespace

std::string formatPlan(const json& r) {
    std::string out;
    out += fmt::format("scenes in {} ({}):\n", r.value("dir", ""), r["scenes"].size());
    for (const auto& s : r["scenes"]) {
        out += fmt::format("  {:<20} {}  environment: {}", s.value("stem", ""), s.value("file", ""),
                           s.value("environment", "-"));
        if (s.contains("environment_origin")) out += " (" + s["environment_origin"].get<std::string>() + ")";
        if (s.contains("error")) out += "\n      error: " + s["error"].get<std::string>();
        out += "\n";
    }
    if (!r["not_scenes"].empty()) {
        out += "not scenes:\n";
        for (const auto& n : r["not_scenes"]) out += fmt::format("  {}: {}\n", n.value("file", ""), n.value("reason", ""));
    }
    out += "stages:\n";
    for (const auto& st : r["stages"]) {
        std::string status = st.value("status", "");
        if (status == "left-out") continue;
        if (status == "ran") status = "run";
        out += fmt::format("  {:<7} {:<16} {:<28} {}\n", status, st.value("stage", ""), who(st), st.value("reason", ""));
    }
    out += "left out:\n";
    for (const auto& st : r["stages"])
        if (st.value("status", "") == "left-out")
            out += fmt::format("  {:<16} {:<28} {}\n", st.value("stage", ""), who(st), st.value("reason", ""));
    return out;
}

std::string formatSummary(const json& r) {
    std::string out;
    const json& s = r["summary"];
    for (const auto& sc : r["scenes"]) {
        if (sc.value("status", "") == "failed")
            out += fmt::format("  FAILED {}: {}\n", sc.value("stem", ""), sc.value("error", ""));
        else
            out += fmt::format("  ok     {:<20} -> {}\n", sc.value("stem", ""), sc.value("output", ""));
    }
    out += fmt::format("{} scenes ({} ok, {} failed); stages: {} ran, {} cached, {} left out, {} failed; {:.2f} s{}\n",
                       s.value("scenes", 0), s.value("scenes_ok", 0), s.value("scenes_failed", 0), s.value("ran", 0),
                       s.value("cached", 0), s.value("left_out", 0), s.value("failed", 0), r.value("wall_seconds", 0.0),
                       r.value("gpu_device_created", false) ? "" : " (no GPU device created)");
    return out;
}

}  // namespace heliograph::turntable
