#include "pipeline/turntable/environment_bake.h"

#include "pipeline/engine/executor.h"
#include "pipeline/turntable/scene_graph.h"
#include "stages/environment/environment_artifact.h"
#include "stages/publish/output_dir.h"

namespace heliograph::turntable {
namespace fs = std::filesystem;
using nlohmann::json;

EnvironmentBake bakeEnvironment(const EnvironmentBakeRequest& rq) {
    publish::checkReplaceable(rq.out, publish::kOutputKindEnvironment, "-o", rq.force);
    const fs::path cacheDir = rq.cache.empty() ? engine::defaultCacheDir() : rq.cache;
    engine::ArtifactCache cache(cacheDir);
    cache.cleanStaleTemps();
    engine::FileIndex index(cacheDir / "file-index.json");
    const EnvironmentInput env = identify(rq.environment, index);

    engine::Graph graph;
    environment::BakeOptions options{rq.settings.intensity, rq.errorTexels};
    EnvironmentNodes nodes = addEnvironment(graph, env, rq.settings, options, {});
    engine::GpuContext gpu(rq.device);
    engine::NodeRecord bakeRecord, lutRecord;
    {
        // The products' GPU textures go with the executor: the files are written from the cache.
        engine::Executor ex(graph, cache, gpu, {});
        ex.obtain(nodes.lut);
        ex.obtain(nodes.bake);
        bakeRecord = ex.record(nodes.bake), lutRecord = ex.record(nodes.lut);
    }
    index.save();

    EnvironmentBake out;
    out.fromCache = bakeRecord.status == engine::Status::Cached;
    out.lutFromCache = lutRecord.status == engine::Status::Cached;
    out.warnings = bakeRecord.warnings;
    const std::string envKey = graph.node(nodes.bake).key, lutKey = graph.node(nodes.lut).key;
    auto envEntry = cache.open(envKey);
    auto lutEntry = cache.open(lutKey);
    if (!envEntry || !lutEntry) throw std::runtime_error("bake: a product left the cache while it was written out");
    json extra = {{"brdf_lut_cache",
                   {{"key", lutKey}, {"hit", out.lutFromCache}, {"file", (lutEntry->dir() / environment::kLutFile).string()}}},
                  {"environment_cache", {{"key", envKey}, {"hit", out.fromCache}}}};
    out.manifest = environment::writeProducts(rq.out, *envEntry, *lutEntry, rq.exr, !out.lutFromCache, lutRecord.seconds,
                                              extra);
    if (gpu.created()) out.device = gpu.device();
    return out;
}

}  // namespace heliograph::turntable
