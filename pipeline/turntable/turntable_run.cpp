#include "pipeline/turntable/turntable_run.h"

#include "pipeline/core/error.h"
#include "pipeline/core/version.h"
#include "pipeline/engine/executor.h"
#include "pipeline/turntable/discovery.h"
#include "pipeline/turntable/scene_plan.h"
#include "pipeline/turntable/turntable_config.h"
#include "stages/bake/lut_cache.h"
#include "stages/bake/sky_params.h"
#include "stages/environment/environment_stages.h"
#include "stages/import/import_stage.h"
#include "stages/import/scene_facts.h"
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
    std::optional<import::SceneFacts> facts;  // empty when the import failed
    std::string importError;                  // set when facts is empty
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
            work[i].facts = import::factsFromSummary(ex.summary(work[i].import));
        } catch (const InputError& e) {
            work[i].importError = e.what();
            work[i].importInputError = true;
        } catch (const std::exception& e) {
            work[i].importError = e.what();
        }
    });

    // Phase 2a: environments, and which of them some consumer reads the irradiance of.
    EnvironmentSpec commandLine;
    if (!o.env.empty()) {
        commandLine.kind = EnvironmentSpec::Kind::File;
        commandLine.file = fs::absolute(o.env).lexically_normal();
        commandLine.origin = "--env";
    }
    std::map<std::string, bool> irradianceWanted;
    for (auto& w : work) {
        if (!w.facts) continue;
        try {
            w.env = resolveEnvironment(commandLine, config.environment, *w.facts, w.found.path);
            if (w.env.kind == EnvironmentSpec::Kind::File) {
                w.envSourceHash = index.hash(w.env.file);
                w.envName = w.env.file.filename().string();
            } else if (w.env.kind == EnvironmentSpec::Kind::Sky) {
                w.envSourceHash = engine::hashText(w.env.sky);
                w.envName = "SkyLight";
            }
            bool& want = irradianceWanted[envIdentity(w.env, w.envSourceHash)];
            want = want || w.facts->needs.irradiance;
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
        if (!w.facts || !w.planError.empty()) continue;
        const std::string& stem = w.found.stem;
        const import::SceneFacts& facts = *w.facts;
        const engine::NodeLabels mine{{"scene", {stem}}};
        const engine::NodeLabels mineLit{{"scene", {stem}}, {"environment", {w.envName}}};
        const ScenePlan plan =
            planScene(facts, w.env, w.envName, config, irradianceWanted[envIdentity(w.env, w.envSourceHash)]);
        for (const auto& l : plan.leftOut)
            leaveOut(workName(l.work), l.work == Work::IrradiancePass ? mineLit : mine, l.reason);
        if (plan.bake) {
            bake::BakeSettings bs = config.bake;
            if (!plan.irradiance) {
                // No consumer reads it; the Baker has no switch to skip the pass, so it runs at 1x1.
                bs.irradianceSize = 1;
                bs.irradianceSourceSize = 8;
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
        }

        // The scene pin: refined when some mesh subdivides.
        NodeId scenePin = w.import;
        if (plan.subdivide)
            scenePin = graph.add(std::make_shared<subdivide::SubdivideStage>(level, plan.tangents), {w.import}, mine);

        render::RenderSettings rs = config.render;
        rs.width = config.width;
        rs.height = config.height;
        rs.frames = config.frames;
        rs.complexity = 0;  // Subdivide already refined; the renderer only triangulates
        rs.keyLight = plan.keyLight;
        rs.shadows = plan.shadowPass;
        if (plan.bake) {
            rs.environmentRotation = rotationMatrix(w.env.rotation);
            rs.environmentTint = w.env.color;
        } else if (w.env.color != glm::vec3(1.0f)) {
            rs.ambient = w.env.color;
        }
        std::vector<std::pair<std::string, std::string>> textures;
        for (const auto& p : facts.textures) {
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
        w.publish = graph.add(std::make_shared<publish::PublishStage>(pp), {renderNode, w.bake, w.lut, std::nullopt}, mine);  // no video yet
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
        if (w.env.kind != EnvironmentSpec::Kind::None || w.facts) {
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
        {"heliograph", kVersion},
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

}  // namespace heliograph::turntable
