#include "pipeline/turntable/scene_graph.h"

#include "stages/thumbnails/thumbnail_stage.h"
#include "stages/video/video_stage.h"

#include "pipeline/turntable/discovery.h"
#include "stages/bake/sky_params.h"
#include "stages/import/import_stage.h"

namespace heliograph::turntable {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
glm::mat3 rotationMatrix(const std::array<double, 9>& r) {
    glm::mat3 m(1.0f);
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) m[col][row] = float(r[3 * row + col]);
    return m;
}

// Content hashes of the external textures a scene reads ("missing" for absent files, which the
// renderer replaces by their factors with a warning).
std::vector<std::pair<std::string, std::string>> textureHashes(const import::SceneFacts& facts,
                                                               engine::FileIndex& index) {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& p : facts.textures) {
        std::error_code ec;
        out.emplace_back(p, fs::is_regular_file(p, ec) ? index.hash(p) : "missing");
    }
    return out;
}
}  // namespace

SceneInput sceneInput(const fs::path& path, engine::FileIndex& index, const import::ImportOptions& options) {
    SceneInput s;
    s.path = fs::absolute(path).lexically_normal();
    s.stem = s.path.stem().string();
    s.options = options;
    auto addClosure = [&](const fs::path& file, const std::string& prefix) {
        LayerClosure closure = layerClosure(file, index);
        for (const auto& [rel, abs] : closure.layers) s.layers.emplace_back(prefix + rel, index.hash(abs));
        for (const auto& m : closure.missing) s.layers.emplace_back(prefix + m, "missing");
    };
    addClosure(s.path, "");
    if (!options.sessionLayer.empty()) addClosure(fs::absolute(options.sessionLayer).lexically_normal(), "session:");
    return s;
}

std::string EnvironmentInput::identity() const {
    if (spec.kind == EnvironmentSpec::Kind::File) return "file:" + sourceHash;
    if (spec.kind == EnvironmentSpec::Kind::Sky) return "sky:" + spec.sky;
    return "";
}

EnvironmentInput identify(const EnvironmentSpec& spec, engine::FileIndex& index) {
    EnvironmentInput e;
    e.spec = spec;
    if (spec.kind == EnvironmentSpec::Kind::File) {
        e.sourceHash = index.hash(spec.file);
        e.name = spec.file.filename().string();
    } else if (spec.kind == EnvironmentSpec::Kind::Sky) {
        e.sourceHash = engine::hashText(spec.sky);
        e.name = "SkyLight";
    }
    return e;
}

NodeId addImport(engine::Graph& graph, const SceneInput& scene) {
    return graph.add(std::make_shared<import::ImportStage>(scene.path, scene.layers, scene.options), {}, {{"scene", {scene.stem}}});
}

EnvironmentNodes addEnvironment(engine::Graph& graph, const EnvironmentInput& env, const bake::BakeSettings& settings,
                                const environment::BakeOptions& options, const engine::NodeLabels& labels) {
    EnvironmentNodes n;
    engine::NodeLabels lit = labels;
    lit["environment"] = {env.name};
    std::shared_ptr<engine::Stage> bake;
    if (env.spec.kind == EnvironmentSpec::Kind::File)
        bake = std::make_shared<environment::LoadEnvironmentStage>(env.spec.file, env.sourceHash, settings,
                                                                   glm::vec3(1.0f), options);
    else
        bake = std::make_shared<environment::SkyLightStage>(bake::parseSkyParams(env.spec.sky), settings, options);
    n.bake = graph.add(bake, {}, lit);
    n.lut = graph.add(std::make_shared<environment::BrdfLutStage>(settings), {}, labels);
    n.probe = graph.add(std::make_shared<environment::LightProbeStage>(env.spec.intensity), {n.bake, n.lut}, lit);
    return n;
}

SceneNodes addScene(engine::Graph& graph, NodeId import, const SceneInput& scene, const import::SceneFacts& facts,
                    const EnvironmentInput& env, const TurntableConfig& config, bool irradianceRead,
                    engine::FileIndex& index, std::vector<LeftOut>& leftOut) {
    SceneNodes n;
    n.import = import;
    const engine::NodeLabels mine{{"scene", {scene.stem}}};
    n.plan = planScene(facts, env.spec, env.name, config, irradianceRead);
    for (const auto& l : n.plan.leftOut) {
        engine::NodeLabels labels = mine;
        if (l.work == Work::IrradiancePass) labels["environment"] = {env.name};
        leftOut.push_back({workName(l.work), labels, l.reason});
    }
    if (n.plan.bake) {
        bake::BakeSettings bs = config.bake;
        if (!n.plan.irradiance) {
            // No consumer reads it; the Baker has no switch to skip the pass, so it runs at 1x1.
            bs.irradianceSize = 1;
            bs.irradianceSourceSize = 8;
        }
        n.environment = addEnvironment(graph, env, bs, {}, mine);
    }

    render::RenderSettings& rs = n.settings;
    rs = config.render;
    rs.width = config.width;
    rs.height = config.height;
    rs.frames = config.frames;
    rs.complexity = config.level;  // RenderScene refines the cage (Subdivide runs inside it)
    rs.keyLight = n.plan.keyLight;
    rs.shadows = n.plan.shadowPass;
    if (n.plan.bake) {
        rs.environmentRotation = rotationMatrix(env.spec.rotation);
        rs.environmentTint = env.spec.color;
    } else if (env.spec.uniformDome) {
        // Even a white dome (colour 1, intensity 1): "!= white" left such a dome at the 0.03
        // default, and multiDomeLights' sphere black under it.
        rs.ambient = env.spec.color;
    }
    std::optional<NodeId> probe;
    if (n.environment) probe = n.environment->probe;
    auto look = std::make_shared<render::RenderSceneStage>(rs, textureHashes(facts, index), config.sheet,
                                                           config.frameFiles);
    look->setDisplay(config.display);
    n.render = graph.add(look, {import, probe}, mine);

    if (config.video != video::VideoFormat::None)
        n.video = graph.add(std::make_shared<videostage::EncodeVideoStage>(config.video, config.fps), {n.render}, mine);
    else
        leftOut.push_back({"EncodeVideo", mine, "no video asked for (--video mp4|webm|gif, or \"video\" in heliograph.json)"});
    const bool usd = import::sceneFormat(scene.path) == import::SceneFormat::Usd;
    if (config.thumbnails && usd)
        n.thumbnails = graph.add(std::make_shared<thumbnails::RenderThumbnailsStage>(look, config.display, scene.stem),
                                 {import, probe}, mine);
    else
        leftOut.push_back({"RenderThumbnails", mine,
                           config.thumbnails ? "not a USD scene: usd-wg's thumbnail layer is for USD assets"
                                             : "no thumbnails asked for (--thumbnails, or \"thumbnails\" in heliograph.json)"});
    return n;
}

json stagesReport(json stages, const std::vector<LeftOut>& leftOut) {
    for (const auto& l : leftOut) {
        json j = {{"stage", l.stage}};
        for (const auto& [group, names] : l.labels)
            if (!names.empty() && !names[0].empty()) j[group] = names[0];
        j["status"] = "left-out";
        j["reason"] = l.reason;
        j["seconds"] = 0.0;
        stages.push_back(std::move(j));
    }
    return stages;
}

}  // namespace heliograph::turntable
