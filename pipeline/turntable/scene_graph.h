// One scene's and one environment's nodes in a stage graph, as every command builds them:
// `run` adds a Publish per scene, `render` copies one scene's frames out, `bake` writes one
// environment's products. The decisions come from planScene (scene_plan.h).
//
//   Import ─► RenderScene ◄─ LightProbe ◄─ LoadEnvironment | SkyLight
//        │         │                   ◄─ BrdfLut
//        │         └─► EncodeVideo                  (config.video)
//        └─► RenderThumbnails ◄─ LightProbe          (config.thumbnails, USD scenes)
// Subdivision runs inside RenderScene (at the configured level), from the authored cage, so
// the shadow pass can draw coarser levels of the same cage; there is no separate node for it.
#pragma once

#include "pipeline/engine/file_index.h"
#include "pipeline/engine/graph.h"
#include "pipeline/turntable/scene_plan.h"
#include "pipeline/turntable/turntable_config.h"
#include "stages/environment/environment_stages.h"
#include "stages/import/import_scene.h"
#include "stages/render/render_scene_stage.h"

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace heliograph::turntable {

using engine::NodeId;

// A scene file and the layers it composes, by content.
struct SceneInput {
    std::filesystem::path path;  // absolute
    std::string stem;
    std::vector<std::pair<std::string, std::string>> layers;  // (path relative to the scene, hash)
    import::ImportOptions options;  // render's --variant, --variant-fallback, --session-layer
};

// A scene file alone (render): its layer closure from the light scan, hashed through the index,
// and the closure of options.sessionLayer (named "session:" + its path relative to its directory).
SceneInput sceneInput(const std::filesystem::path& path, engine::FileIndex& index,
                      const import::ImportOptions& options = {});

// A resolved environment with its identity: name ("studio.hdr", "SkyLight", "" for constant
// ambient) and the content hash its bake is keyed by.
struct EnvironmentInput {
    EnvironmentSpec spec;
    std::string name;
    std::string sourceHash;
    // Same bytes (or the same sky), same bake: what scenes sharing an environment agree on.
    std::string identity() const;
};
EnvironmentInput identify(const EnvironmentSpec& spec, engine::FileIndex& index);

// A stage instance the planner left out, with the reason (reported beside the graph's nodes).
struct LeftOut {
    std::string stage;
    engine::NodeLabels labels;
    std::string reason;
};

NodeId addImport(engine::Graph& graph, const SceneInput& scene);

struct EnvironmentNodes {
    NodeId bake = 0, lut = 0, probe = 0;
};
// bake::BakeSettings as given (the irradiance already reduced where nobody reads it).
EnvironmentNodes addEnvironment(engine::Graph& graph, const EnvironmentInput& env, const bake::BakeSettings& settings,
                                const environment::BakeOptions& options, const engine::NodeLabels& labels);

struct SceneNodes {
    NodeId import = 0, render = 0;
    std::optional<NodeId> video, thumbnails;  // EncodeVideo, RenderThumbnails: when asked for
    std::optional<EnvironmentNodes> environment;
    render::RenderSettings settings;
    ScenePlan plan;
};
// Everything after Import for one scene; what planScene leaves out is appended to `leftOut`.
SceneNodes addScene(engine::Graph& graph, NodeId import, const SceneInput& scene, const import::SceneFacts& facts,
                    const EnvironmentInput& env, const TurntableConfig& config, bool irradianceRead,
                    engine::FileIndex& index, std::vector<LeftOut>& leftOut);

// Stage reports (Executor::report) with the left-out instances appended.
nlohmann::json stagesReport(nlohmann::json executorReport, const std::vector<LeftOut>& leftOut);

}  // namespace heliograph::turntable
