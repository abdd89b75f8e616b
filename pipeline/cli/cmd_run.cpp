// heliograph run [DIR]: every scene of an asset directory, imported, lit, rendered as a
// turntable and published into OUT/<scene>/, incrementally: only what changed runs again.
// heliograph plan [DIR]: the same decisions without doing the work (cmd_plan.cpp).
#include "pipeline/cli/commands.h"
#include "pipeline/turntable/turntable_run.h"

#include <iostream>
#include <optional>

namespace heliograph::cli {

struct TurntableArgs {
    std::string dir = "examples/showroom";
    std::string out = "renders";
    std::string env, cache, complexity, size;
    int jobs = 1;
    std::optional<std::uint32_t> frames, cubeSize, startFrame;
    std::vector<std::string> only;
    bool planAll = false, bakesOnly = false;
    std::optional<std::string> video;
    std::optional<double> fps;
    std::string ocio, display, view;
    bool thumbnails = false;
    bool prune = false;
    bool json = false;
    AssetRootArgs root;
    GpuOptions gpu;
};

// Shared by run and plan: the same flags mean the same thing.
void addTurntableOptions(CLI::App& cmd, TurntableArgs& a) {
    cmd.add_option("dir", a.dir, "asset directory (default examples/showroom)");
    cmd.add_option("-o,--out", a.out, "output directory (default renders)");
    cmd.add_option("--env", a.env, "lat-long HDR/EXR lighting every scene (overrides DomeLights and heliograph.json)");
    cmd.add_option("--cache", a.cache, "artifact cache directory (default $XDG_CACHE_HOME/heliograph)");
    cmd.add_option("-j,--jobs", a.jobs, "scenes in flight at once (CPU stages run in parallel; GPU work serialises)")
        ->check(CLI::Range(1, 256));
    cmd.add_option("--frames", a.frames, "turntable frames (default from heliograph.json, else 24)");
    cmd.add_option("--start-frame", a.startFrame,
                   "number of the first frame: frames/frame.####.png from it, usdrecord's frame format (1)")
        ->check(CLI::Range(0u, 9999999u));
    cmd.add_option("--size", a.size, "frame size WIDTHxHEIGHT (default from heliograph.json, else 512x512)");
    cmd.add_option("--complexity", a.complexity, "subdivision: low | medium | high | veryhigh (usdrecord's levels)");
    cmd.add_option("--cube-size", a.cubeSize, "environment cube face size (power of two; default: the source height / 2)");
    cmd.add_option("--only", a.only,
                   "only these scenes (stems as in OUT/<stem>, paths relative to DIR, or file names; comma-separated "
                   "or repeated), planned as a run of them alone; OUT's report.json and index.html are left as they are")
        ->delimiter(',');
    cmd.add_flag("--plan-all", a.planAll,
                 "with --only: plan every scene of DIR as a run of all of them does, run only the named ones (their "
                 "cache keys are then the whole run's: what `submit`'s tasks run)");
    cmd.add_flag("--bakes-only", a.bakesOnly,
                 "build only the environment bakes and BRDF table of the scenes, publish nothing (`submit`'s bake job)");
    cmd.add_option("--video", a.video, "also a video per scene: mp4 (H.264) | webm (VP9) | gif | none")
        ->check(CLI::IsMember({"mp4", "webm", "gif", "none"}));
    cmd.add_option("--fps", a.fps, "frame rate of the videos and of turntable.usda (default 24)");
    cmd.add_flag("--thumbnails", a.thumbnails,
                 "also each USD scene's thumbnail, six cards and NAME_thumbnail.usda (into OUT, never beside the asset)");
    cmd.add_option("--ocio", a.ocio, "OpenColorIO config (default $OCIO, else the built-in one; 'builtin' forces it)");
    cmd.add_option("--display", a.display, "OCIO display (default: the config's)");
    cmd.add_option("--view", a.view, "OCIO view (default: the config's; built-in: Neutral | ACES fitted | Raw)");
    cmd.add_flag("--prune", a.prune,
                 "remove the outputs in OUT of scenes that are no longer in DIR (default: keep and list them)");
    addAssetRootOptions(cmd, a.root, "heliograph.json's asset_root, else DIR");
    cmd.add_flag("--json", a.json, "print the report (report.json) to stdout, and progress as JSON lines on stderr");
    addGpuOptions(cmd, a.gpu);
}

turntable::TurntableOptions turntableOptions(const TurntableArgs& a, bool plan, engine::Progress* progress) {
    turntable::TurntableOptions o;
    o.dir = a.dir;
    o.out = a.out;
    o.env = a.env;
    o.cache = a.cache;
    o.jobs = a.jobs;
    o.frames = a.frames;
    o.prune = a.prune;
    o.only = a.only;
    o.planAll = a.planAll;
    o.bakesOnly = a.bakesOnly;
    o.startFrame = a.startFrame;
    if (!a.size.empty()) o.size = a.size;
    if (!a.complexity.empty()) o.complexity = a.complexity;
    o.cubeSize = a.cubeSize;
    o.video = a.video;
    o.fps = a.fps;
    if (a.thumbnails) o.thumbnails = true;
    o.ocio = a.ocio;
    o.display = a.display;
    o.view = a.view;
    o.plan = plan;
    for (const auto& r : checkedAssetRoots(a.root.roots, "--asset-root")) o.assetRoots.emplace_back(r);
    o.allowOutsideRoot = a.root.allowOutside;
    o.device = {a.gpu.device, a.gpu.validation};
    o.progress = progress;
    return o;
}

Command registerRun(CLI::App& app) {
    auto* cmd = app.add_subcommand("run", "render turntables of every scene in an asset directory, incrementally");
    cmd->footer("Exit status: 0 every scene published; 2 some failed, all on bad input; 1 some failed internally.");
    auto a = std::make_shared<TurntableArgs>();
    addTurntableOptions(*cmd, *a);
    return [a]() {
        // Live on a terminal, JSON lines with --json, quiet when stdout is a file or a pipe.
        engine::Progress progress(stderr, engine::Progress::modeFor(a->json));
        auto result = turntable::runTurntables(turntableOptions(*a, false, &progress));
        if (a->json) std::cout << result.report.dump(2) << "\n";
        else std::cout << turntable::formatSummary(result.report);
        return result.exitStatus;
    };
}

}  // namespace heliograph::cli

namespace heliograph::cli {
std::shared_ptr<TurntableArgs> makeTurntableArgs() { return std::make_shared<TurntableArgs>(); }
bool turntableJson(const TurntableArgs& a) { return a.json; }
}  // namespace heliograph::cli
