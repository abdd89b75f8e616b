// Each subcommand registers itself on the CLI11 app and returns the callback that runs it
// after parsing. The callback returns the process exit status.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <memory>

namespace heliograph::gpu {
class Device;
}
namespace heliograph::engine {
class Progress;
}
namespace heliograph::turntable {
struct TurntableOptions;
}
namespace heliograph::import {
struct ImportOptions;
}

namespace heliograph::cli {

using Command = std::function<int()>;

// Options every GPU command shares.
struct GpuOptions {
    std::string device;  // --device NAME|INDEX (else $HELIOGRAPH_DEVICE, else automatic)
    bool validation = false;
};
void addGpuOptions(CLI::App& cmd, GpuOptions& options);
// The exit status of a GPU command that got this far: 1 if the validation layers reported errors
// (printed once on stderr), else 0.
int gpuExitStatus(const gpu::Device& device);

// --asset-root DIR (repeatable) and --allow-outside-root, the same on every command that reads
// scenes (scene_options.cpp).
struct AssetRootArgs {
    std::vector<std::string> roots;
    bool allowOutside = false;
};
void addAssetRootOptions(CLI::App& cmd, AssetRootArgs& a, const std::string& defaultRoot);
// The roots, absolute; InputError naming `where` for one that is not a directory.
std::vector<std::string> checkedAssetRoots(const std::vector<std::string>& roots, const std::string& where);

// What inspect and render read a scene with: --variant, --variant-fallback, --session-layer and
// the asset root (default import::defaultAssetRoot of the scene).
struct SceneReadArgs {
    std::vector<std::string> variants;
    std::vector<std::string> variantFallbacks;
    std::string sessionLayer;
    AssetRootArgs root;
};
void addSceneReadOptions(CLI::App& cmd, SceneReadArgs& a);
// InputError naming the flag for a malformed one.
import::ImportOptions importOptions(const SceneReadArgs& a, const std::string& scene);

// The options run, plan and submit share (defined in cmd_run.cpp, where run parses them).
struct TurntableArgs;
std::shared_ptr<TurntableArgs> makeTurntableArgs();
void addTurntableOptions(CLI::App& cmd, TurntableArgs& a);
turntable::TurntableOptions turntableOptions(const TurntableArgs& a, bool plan, engine::Progress* progress);
bool turntableJson(const TurntableArgs& a);

Command registerBake(CLI::App& app);
Command registerDoctor(CLI::App& app);
Command registerInspect(CLI::App& app);
Command registerReport(CLI::App& app);
Command registerRender(CLI::App& app);
Command registerRun(CLI::App& app);
Command registerPlan(CLI::App& app);
Command registerCache(CLI::App& app);
Command registerSubmit(CLI::App& app);

}  // namespace heliograph::cli
