#include "pipeline/turntable/turntable_run.h"

#include "pipeline/core/error.h"
#include "pipeline/core/version.h"
#include "pipeline/engine/executor.h"
#include "pipeline/turntable/discovery.h"
#include "pipeline/turntable/scene_graph.h"
#include "pipeline/turntable/turntable_config.h"
#include "stages/import/import_stage.h"
#include "stages/import/scene_facts.h"
#include "pipeline/engine/file_lock.h"
#include "stages/publish/output_dir.h"
#include "stages/publish/asset_layer.h"
#include "stages/publish/publish_stage.h"
#include "stages/publish/run_report.h"
#include "stages/subdivide/refine.h"

#include <fmt/format.h>

#include <chrono>
#include <map>
#include <set>

namespace heliograph::turntable {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// In OUT: held while a run writes it.
constexpr const char* kOutLockFile = ".heliograph-run.lock";
// In OUT: one lock per scene an --only run writes.
constexpr const char* kSceneLocksDir = ".heliograph-locks";

struct SceneWork {
    DiscoveredScene found;
    SceneInput input;
    NodeId import = 0;
    std::optional<import::SceneFacts> facts;  // empty when the import failed
    std::string importError;                  // set when facts is empty
    bool importInputError = false;
    EnvironmentInput env;
    NodeId publish = 0;
    std::string planError;
};

std::string relativeTo(const fs::path& target, const fs::path& base) {
    fs::path r = fs::absolute(target).lexically_normal().lexically_relative(fs::absolute(base).lexically_normal());
    return r.empty() ? fs::absolute(target).string() : r.generic_string();
}

// heliograph.json, then the flags.
TurntableConfig runConfig(const TurntableOptions& o) {
    TurntableConfig config = loadTurntableConfig(o.dir);
    if (o.frames) {
        checkFrames(*o.frames, "--frames");
        config.frames = *o.frames;
    }
    if (o.startFrame) config.frameFiles.first = *o.startFrame;
    if (o.size) std::tie(config.width, config.height) = parseSize(*o.size, "--size");
    if (o.complexity) config.complexity = *o.complexity;
    if (o.cubeSize) {
        checkCubeSize(*o.cubeSize, "--cube-size");
        config.bake.cubeSize = *o.cubeSize;
    }
    try {
        config.level = subdivide::complexityLevel(config.complexity);
    } catch (const InputError&) {
        throw InputError("--complexity", "must be low, medium, high or veryhigh, not '" + config.complexity + "'");
    }
    if (!o.env.empty() && !fs::is_regular_file(o.env)) throw InputError(o.env.string(), "--env: no such file");
    if (o.video) {
        try {
            config.video = video::parseVideoFormat(*o.video);
        } catch (const std::invalid_argument& e) {
            throw InputError("--video", e.what());
        }
    }
    if (o.fps) {
        if (!(*o.fps > 0 && *o.fps <= 1000)) throw InputError("--fps", "must be in (0, 1000]");
        config.fps = *o.fps;
    }
    if (o.thumbnails) config.thumbnails = *o.thumbnails;
    if (!o.ocio.empty()) config.displayRequest.ocio = o.ocio;
    if (!o.display.empty()) config.displayRequest.display = o.display;
    if (!o.view.empty()) config.displayRequest.view = o.view;
    resolveDisplay(config);
    return config;
}

// Phase 1: every scene's Import node, and its facts: from the cache's summary when it holds
// one, else imported (CPU, in parallel).
// Where a run's scenes may read: --asset-root, else heliograph.json's asset_root, else DIR (the
// same root for every scene: a kit's layers reference ../geo and ../materials inside it).
import::ImportOptions runImportOptions(const TurntableOptions& o, const TurntableConfig& config) {
    import::ImportOptions options;
    const auto& roots = o.assetRoots.empty() ? config.assetRoots : o.assetRoots;
    for (const auto& r : roots) options.assetRoots.push_back(fs::absolute(r).lexically_normal().string());
    if (options.assetRoots.empty()) options.assetRoots.push_back(fs::absolute(o.dir).lexically_normal().string());
    options.allowOutsideRoot = o.allowOutsideRoot;
    return options;
}

std::vector<SceneWork> importScenes(const std::vector<DiscoveredScene>& scenes, const import::ImportOptions& options,
                                    engine::Graph& graph, engine::Executor& ex, engine::FileIndex& index, int jobs) {
    std::vector<SceneWork> work;
    for (const auto& s : scenes) {
        SceneWork w;
        w.found = s;
        w.input.path = s.path;
        w.input.stem = s.stem;
        w.input.options = options;
        for (const auto& [rel, abs] : s.layers) w.input.layers.emplace_back(rel, index.hash(abs));
        for (const auto& m : s.missing) w.input.layers.emplace_back(m, "missing");
        w.import = addImport(graph, w.input);
        work.push_back(std::move(w));
    }
    engine::Executor::parallelFor(work.size(), jobs, [&](std::size_t i) {
        try {
            work[i].facts = import::factsFromSummary(ex.summary(work[i].import));
        } catch (const InputError& e) {
            work[i].importError = e.what();
            work[i].importInputError = true;
        } catch (const std::exception& e) {
            work[i].importError = e.what();
        }
    });
    return work;
}

// Phase 2a: each scene's environment, and whether some scene lit by it reads its irradiance.
std::map<std::string, bool> resolveEnvironments(std::vector<SceneWork>& work, const TurntableOptions& o,
                                                const TurntableConfig& config, engine::FileIndex& index) {
    EnvironmentSpec commandLine;
    if (!o.env.empty()) {
        commandLine.kind = EnvironmentSpec::Kind::File;
        commandLine.file = fs::absolute(o.env).lexically_normal();
        commandLine.origin = "--env";
    }
    std::map<std::string, bool> irradianceRead;
    for (auto& w : work) {
        if (!w.facts) continue;
        try {
            w.env = identify(resolveEnvironment(commandLine, config.environment, *w.facts, w.found.path), index);
            bool& read = irradianceRead[w.env.identity()];
            read = read || w.facts->needs.irradiance;
        } catch (const InputError& e) {
            w.planError = e.what();
        }
    }
    return irradianceRead;
}

NodeId addPublish(engine::Graph& graph, const SceneWork& w, const SceneNodes& n, const TurntableOptions& o,
                  const TurntableConfig& config, engine::FileIndex& index) {
    publish::PublishParams pp;
    pp.outDir = o.out;
    pp.stem = w.found.stem;
    pp.assetPath = relativeTo(w.found.path, o.out / w.found.stem);
    pp.sceneHash = index.hash(w.found.path);
    pp.frames = config.frames;
    pp.firstFrame = config.frameFiles.first;
    pp.framesPerSecond = config.fps;
    pp.environment = w.env.name;
    pp.sourceHash = w.env.sourceHash;
    pp.intensity = w.env.spec.intensity;
    pp.color = w.env.spec.color;
    pp.rotation = w.env.spec.rotation;
    pp.ambient = n.settings.ambient;
    pp.sceneDome = w.env.spec.origin.starts_with("DomeLight");
    pp.metersPerUnit = w.facts->metersPerUnit;
    std::optional<NodeId> bake, lut;
    if (n.environment) bake = n.environment->bake, lut = n.environment->lut;
    // OpenUSD opens a glTF file only through a plugin: Publish writes the imported scene as asset.usda.
    std::optional<NodeId> scene;
    if (!publish::openUsdOpens(w.found.path.string())) scene = w.import;
    return graph.add(std::make_shared<publish::PublishStage>(pp), {n.render, bake, lut, n.video, n.thumbnails, scene},
                     {{"scene", {w.found.stem}}});
}

// OUT/<stem>/ directories published for scenes that are no longer in DIR: listed, and removed
// with --prune (only what holds nothing but its publish.json's files: ours to remove).
json staleOutputs(const TurntableOptions& o, const Discovery& found) {
    json stale = json::array();
    std::set<std::string> current;
    for (const auto& s : found.scenes) current.insert(s.stem);
    std::error_code ec;
    if (!fs::is_directory(o.out, ec)) return stale;
    for (const auto& e : fs::directory_iterator(o.out, ec)) {
        if (!e.is_directory(ec) || current.count(e.path().filename().string())) continue;
        auto m = publish::outputManifest(e.path());
        if (!m || m->kind != publish::kOutputKindPublished) continue;
        json s = {{"output", e.path().string()}, {"stem", e.path().filename().string()}};
        if (o.prune && !o.plan) {
            try {
                publish::checkReplaceable(e.path(), publish::kOutputKindPublished, "--prune", false);
                fs::remove_all(e.path());
                s["status"] = "removed";
                s["reason"] = "its scene is no longer in " + o.dir.string() + " (--prune)";
            } catch (const InputError& x) {
                s["status"] = "kept";
                s["reason"] = std::string("its scene is no longer in the directory, but ") + x.what();
            }
        } else {
            s["status"] = "stale";
            s["reason"] = "its scene is no longer in " + o.dir.string() + ": kept (run --prune removes it)";
        }
        stale.push_back(std::move(s));
    }
    return stale;
}

struct SceneCounts {
    int ok = 0, failed = 0;
    bool allInput = true;  // every failure was bad input
};

json scenesReport(const std::vector<SceneWork>& work, const engine::Executor& ex, const TurntableOptions& o,
                  SceneCounts& counts) {
    json scenes = json::array();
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
        if (w.facts && w.planError.empty()) {
            s["environment"] = w.env.name.empty() ? "constant ambient" : w.env.name;
            s["environment_origin"] = w.env.spec.origin;
        }
        if (error.empty()) {
            s["status"] = o.plan ? "planned" : "ok";
            if (!o.plan) s["output"] = (o.out / w.found.stem).string();
            ++counts.ok;
        } else {
            s["status"] = "failed";
            s["error"] = error;
            ++counts.failed;
            counts.allInput = counts.allInput && input;
        }
        scenes.push_back(std::move(s));
    }
    return scenes;
}

json notScenesReport(const Discovery& found, const std::vector<SceneWork>& work, const fs::path& dir) {
    json notScenes = json::array();
    for (const auto& n : found.others) notScenes.push_back({{"file", relativeTo(n.path, dir)}, {"reason", n.reason}});
    for (const auto& w : work)
        for (const auto& m : w.found.missing)
            notScenes.push_back({{"file", m}, {"reason", "referenced by " + w.found.stem + " but missing"}});
    return notScenes;
}

// Two runs into one OUT would mix their frames and reports: a run of every scene holds OUT
// alone; --only runs share it, each holding the scenes it writes. A second writer is refused.
std::vector<engine::FileLock> lockOut(const TurntableOptions& o, const std::vector<DiscoveredScene>& scenes) {
    using Mode = engine::FileLock::Mode;
    std::vector<engine::FileLock> locks;
    auto take = [&](const fs::path& file, Mode mode, const std::string& what) {
        locks.push_back(engine::FileLock::tryAcquire(file, mode));
        if (!locks.back().locked())
            throw InputError("--out", what + " is being written by another heliograph run: wait for it, or choose "
                                             "another --out");
    };
    fs::create_directories(o.out);
    take(o.out / kOutLockFile, o.only.empty() ? Mode::Exclusive : Mode::Shared, o.out.string());
    if (!o.only.empty())
        for (const auto& s : scenes)
            take(o.out / kSceneLocksDir / (s.stem + ".lock"), Mode::Exclusive, (o.out / s.stem).string());
    return locks;
}

// What a writer of OUT killed before its rename left there: the staging directory of a scene
// (<scene>.tmp-<pid>-<n>) or the temporary of report.json and index.html. The locks just taken
// prove its writer is gone (a run of every scene holds OUT alone; an --only run holds its scenes),
// so they are removed whatever host wrote them; without this a kill -9 during publish left a
// staging folder in OUT for good.
void removeDeadWritersTemps(const TurntableOptions& o, const std::vector<DiscoveredScene>& scenes) {
    std::set<std::string> held;
    for (const auto& s : scenes) held.insert(s.stem + ".tmp-");
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(o.out, ec)) {
        const std::string name = e.path().filename().string();
        const std::size_t at = name.find(".tmp-");
        if (at == std::string::npos) continue;
        if (!o.only.empty() && !held.count(name.substr(0, at + 5))) continue;
        std::error_code ignored;
        fs::remove_all(e.path(), ignored);
    }
}

}  // namespace

TurntableResult runTurntables(const TurntableOptions& o) {
    const auto wallStart = std::chrono::steady_clock::now();
    const TurntableConfig config = runConfig(o);
    publish::checkCreatable(o.out, "--out");
    const fs::path cacheDir = o.cache.empty() ? engine::defaultCacheDir() : o.cache;
    engine::ArtifactCache cache(cacheDir);
    engine::FileIndex index(cacheDir / "file-index.json");
    const Discovery found = discoverScenes(o.dir, index, o.out);
    const std::vector<DiscoveredScene> selected = o.only.empty() ? found.scenes : selectScenes(found, o.only, o.dir);
    std::vector<engine::FileLock> outLocks;
    if (!o.plan) {
        outLocks = lockOut(o, selected);
        removeDeadWritersTemps(o, selected);
        cache.cleanStaleTemps();
    }

    engine::Graph graph;
    engine::GpuContext gpu(o.device);
    engine::ExecutorOptions eo;
    eo.jobs = std::max(1, o.jobs);
    eo.readOnly = o.plan;
    eo.progress = o.progress;
    engine::Executor ex(graph, cache, gpu, eo);

    std::vector<SceneWork> work = importScenes(o.planAll ? found.scenes : selected, runImportOptions(o, config), graph, ex,
                                              index, eo.jobs);
    std::map<std::string, bool> irradianceRead = resolveEnvironments(work, o, config, index);
    if (o.planAll && !o.only.empty()) {  // planned with every scene; only the selected run
        std::set<std::string> keep;
        for (const auto& s : selected) keep.insert(s.stem);
        std::erase_if(work, [&](const SceneWork& w) { return !keep.count(w.found.stem); });
    }
    // Phase 2b: the rest of each scene's graph.
    std::vector<NodeId> sinks;
    std::vector<LeftOut> leftOut;
    for (auto& w : work) {
        if (!w.facts || !w.planError.empty()) continue;
        graph.setOutputKey(w.import, w.facts->contentHash);
        SceneNodes n = addScene(graph, w.import, w.input, *w.facts, w.env, config, irradianceRead[w.env.identity()],
                                index, leftOut);
        if (o.bakesOnly) {  // the scene's outcome is its bake's (Import's when it has no environment)
            w.publish = n.environment ? n.environment->bake : w.import;
            if (n.environment) sinks.insert(sinks.end(), {n.environment->bake, n.environment->lut});
            continue;
        }
        w.publish = addPublish(graph, w, n, o, config, index);
        sinks.push_back(w.publish);
    }

    if (o.progress) {
        o.progress->setTotal(graph.size());
        o.progress->countScenes(sinks.size(), "Publish");
    }
    if (o.plan) ex.predict(sinks);
    else ex.runSinks(sinks);
    if (o.progress) o.progress->done();

    const json stages = stagesReport(ex.report(), leftOut);
    SceneCounts sc;
    json scenes = scenesReport(work, ex, o, sc);
    std::map<std::string, int> counts;
    for (const auto& st : stages) ++counts[st["status"].get<std::string>()];
    json report = {
        {"heliograph", kVersion},
        {"kind", publish::kOutputKindRun},
        {"command", o.plan ? "plan" : "run"},
        {"dir", o.dir.string()},
        {"out", o.out.string()},
        {"cache", cacheDir.string()},
        {"jobs", eo.jobs},
        {"settings", {{"frames", config.frames}, {"size", fmt::format("{}x{}", config.width, config.height)},
                      {"complexity", config.complexity}, {"cube_size", config.bake.cubeSize},
                      {"lut_size", config.bake.lutSize}, {"fps", config.fps},
                      {"video", video::formatName(config.video)}, {"thumbnails", config.thumbnails},
                      {"display", {{"config", config.display.builtin() ? "builtin" : config.display.config.string()},
                                   {"display", config.display.display}, {"view", config.display.view}}}}},
        {"scenes", scenes},
        {"not_scenes", notScenesReport(found, work, o.dir)},
        {"stages", stages},
        {"stale", staleOutputs(o, found)},
        {"summary", {{"scenes", work.size()}, {"scenes_ok", sc.ok}, {"scenes_failed", sc.failed},
                     {"ran", counts["ran"]}, {"cached", counts["cached"]}, {"left_out", counts["left-out"]},
                     {"failed", counts["failed"]}}},
        {"gpu_device_created", gpu.created()},
        {"files_hashed", index.hashed()},
        {"files_reused", index.reused()},
    };
    if (gpu.created()) report["device"] = gpu.device()->info().name;
    report["wall_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    if (!o.only.empty()) report["only"] = o.only;
    if (!o.plan) {
        index.save();
        // OUT's report and index describe every scene: a run of some of them leaves them be.
        if (o.only.empty()) {
            publish::writeRunReport(o.out, report);
            publish::writeIndexHtml(o.out, report);
        }
    }
    TurntableResult result;
    result.report = std::move(report);
    result.exitStatus = sc.failed == 0 ? 0 : sc.allInput ? 2 : 1;
    return result;
}

}  // namespace heliograph::turntable
