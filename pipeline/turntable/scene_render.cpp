#include "pipeline/turntable/scene_render.h"

#include "pipeline/core/atomic_file.h"
#include "pipeline/core/version.h"
#include "pipeline/engine/executor.h"
#include "pipeline/turntable/scene_graph.h"
#include "stages/import/scene_facts.h"
#include "stages/publish/output_dir.h"
#include "stages/render/render_scene_stage.h"
#include "stages/render/view_setup.h"
#include "stages/thumbnails/thumbnail_stage.h"

#include <fstream>

namespace heliograph::turntable {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
// What lit the turntable, in words: the command line's environment as given, the DomeLight
// with its file, or the constant ambient.
std::string describe(const EnvironmentInput& env, const import::SceneFacts& facts, const std::string& given) {
    if (!given.empty()) return given;
    if (env.spec.kind == EnvironmentSpec::Kind::File && facts.dome)
        return "DomeLight " + facts.dome->name + " (" + env.spec.file.string() + ")";
    if (env.spec.kind == EnvironmentSpec::Kind::Sky) return "SkyLight";
    return "none (constant ambient)";
}

double ranMs(const engine::Executor& ex, NodeId id) {
    auto r = ex.record(id);
    return r.status == engine::Status::Ran ? 1000.0 * r.seconds : 0.0;
}

// The turntable's files, copied out of its cache entry (each verified as it is read) into
// `out`, replaced atomically: the staged directory is synced and renamed as a whole.
// With them the video (EncodeVideo's entry) and the thumbnails, cards and their layer
// (RenderThumbnails' entry), when asked for.
void copyFrames(const engine::ArtifactReader& entry, json info, const fs::path& scene, const fs::path& out,
                const engine::ArtifactReader* video, const engine::ArtifactReader* pictures) {
    StagedDirectory staged(out);
    std::vector<std::string> files;
    auto put = [&](const std::string& name, const std::vector<std::uint8_t>& bytes) {
        const fs::path to = staged.path() / name;
        if (to.has_parent_path()) fs::create_directories(to.parent_path());
        std::ofstream f(to, std::ios::binary);
        f.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
        if (!f.flush()) throw std::runtime_error("cannot write " + to.string());
        files.push_back(name);
    };
    for (const auto& name : render::turntableFiles(info)) put(name, entry.read(name));
    if (video)
        for (const auto& name : video->files())
            if (name.starts_with("turntable.")) put(name, video->read(name));
    if (pictures)
        for (const auto& [name, bytes] :
             thumbnails::deliveredPictures(*pictures, fs::relative(fs::absolute(scene), fs::absolute(out)).generic_string()))
            put(name, bytes);
    // The manifest that makes the directory ours (what a later render may replace).
    info["heliograph"] = kVersion;
    info["kind"] = publish::kOutputKindTurntable;
    info["scene"] = scene.string();
    info["files"] = files;
    writeFileAtomic(staged.path() / "render.json", info.dump(1) + "\n");
    staged.commit();
}
}  // namespace

SceneRender renderScene(const SceneRenderRequest& rq) {
    publish::checkReplaceable(rq.out, publish::kOutputKindTurntable, "-o", rq.force);
    const fs::path cacheDir = rq.cache.empty() ? engine::defaultCacheDir() : rq.cache;
    engine::ArtifactCache cache(cacheDir);
    cache.cleanStaleTemps();
    engine::FileIndex index(cacheDir / "file-index.json");
    const SceneInput input = sceneInput(rq.scene, index, rq.importOptions);

    engine::Graph graph;
    engine::GpuContext gpu(rq.device);
    engine::ExecutorOptions eo;
    NodeId renderNode = 0;
    eo.onStep = [&](NodeId id, const engine::StepReport& r) {
        if (id == renderNode) rq.frameDone(r);
    };
    engine::Executor ex(graph, cache, gpu, eo);

    const NodeId importNode = addImport(graph, input);
    auto scene = ex.obtain(importNode).get<scene::Scene>();
    const import::SceneFacts facts = import::sceneFacts(*scene);
    graph.setOutputKey(importNode, facts.contentHash);
    // A --camera that names no camera fails now, not after the bake.
    (void)render::chooseCamera(*scene, rq.config.render, render::sceneSphere(*scene));
    EnvironmentSpec none;
    const EnvironmentInput env =
        identify(resolveEnvironment(rq.environment, none, facts, input.path), index);
    std::vector<LeftOut> leftOut;
    SceneNodes nodes = addScene(graph, importNode, input, facts, env, rq.config, facts.needs.irradiance, index, leftOut);
    renderNode = nodes.render;
    SceneRender out;
    if (nodes.environment) {
        ex.obtain(nodes.environment->probe);  // the environment's file fails here, before any frame
        out.bakeMs = ranMs(ex, nodes.environment->bake) + ranMs(ex, nodes.environment->lut);
    }
    for (const auto& w : facts.warnings) rq.warn(w);
    if (rq.config.render.spin == render::RenderSettings::Spin::Environment && !nodes.environment)
        rq.warn("--spin environment: there is no environment to turn (no --env, --sky or DomeLight texture); every "
                "frame is the same");

    out.info = ex.obtain(nodes.render).get<render::RenderedTurntable>()->info;
    out.fromCache = ex.record(nodes.render).status == engine::Status::Cached;
    for (const auto& w : out.info.at("warnings")) rq.warn(w.get<std::string>());
    index.save();
    auto entry = cache.open(graph.node(nodes.render).key);
    if (!entry) throw std::runtime_error("render: the frames left the cache before they were copied out");
    auto entryOf = [&](const std::optional<NodeId>& node) -> std::optional<engine::ArtifactReader> {
        if (!node) return std::nullopt;
        ex.obtain(*node);
        auto e = cache.open(graph.node(*node).key);
        if (!e) throw std::runtime_error("render: " + graph.node(*node).stage->name() + " left the cache before it was copied out");
        return e;
    };
    const auto video = entryOf(nodes.video);
    const auto pictures = entryOf(nodes.thumbnails);
    copyFrames(*entry, out.info, input.path, rq.out, video ? &*video : nullptr, pictures ? &*pictures : nullptr);
    out.environment = describe(env, facts, rq.environmentLabel);
    if (gpu.created()) out.device = gpu.device();
    return out;
}

}  // namespace heliograph::turntable
