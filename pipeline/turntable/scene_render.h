// `heliograph render`: one scene as a turntable graph (Import, the environment's nodes,
// RenderScene) through the executor and artifact cache that `run` uses, with the same planning
// (scene_plan.h); the rendered frames are then copied from the RenderScene entry into `out`,
// which is replaced atomically, with render.json (kind "turntable") listing what it holds. `out`
// is replaced only when it holds nothing but an earlier render's files (publish/output_dir.h).
// Everything that can fail on bad input (the output directory, the scene, --camera, the
// environment's file) fails before any frame is rendered and before `out` is touched.
#pragma once

#include "pipeline/engine/stage.h"
#include "pipeline/gpu/device.h"
#include "pipeline/turntable/turntable_config.h"
#include "stages/import/import_scene.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace heliograph::turntable {

struct SceneRenderRequest {
    std::filesystem::path scene;
    import::ImportOptions importOptions;  // --variant, --variant-fallback, --session-layer
    EnvironmentSpec environment;  // --env / --sky; Kind::None: the scene's DomeLight, else ambient
    std::string environmentLabel;  // how the command line named it ("studio.hdr", "SkyLight")
    TurntableConfig config;       // frames, size, level, bake, render settings, frame naming
    std::filesystem::path out;
    bool force = false;  // replace `out` even when it holds files Heliograph did not write there
    std::filesystem::path cache;  // empty: engine::defaultCacheDir()
    gpu::DeviceOptions device;
    std::function<void(const std::string&)> warn = [](const std::string&) {};
    std::function<void(const engine::StepReport&)> frameDone = [](const engine::StepReport&) {};
};

struct SceneRender {
    nlohmann::json info;      // render.json of the RenderScene entry
    std::string environment;  // what lit it, in words
    double bakeMs = 0;        // LoadEnvironment / SkyLight and BrdfLut, when they ran now
    bool fromCache = false;   // the frames were in the cache
    std::shared_ptr<gpu::Device> device;  // null when nothing needed the GPU
};

SceneRender renderScene(const SceneRenderRequest& request);

}  // namespace heliograph::turntable
