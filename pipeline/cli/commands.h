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
