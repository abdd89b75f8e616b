// heliograph plan [DIR]: what `run` would do — the scenes found and the files that are not
// scenes (and why), every stage instance that would run or is cached, and what is left out with
// one reason per line. Imports a scene only when its summary is not in the cache (in memory;
// plan writes nothing).
#include "pipeline/cli/commands.h"
#include "pipeline/turntable/turntable_run.h"

#include <iostream>

namespace heliograph::cli {

Command registerPlan(CLI::App& app) {
    auto* cmd = app.add_subcommand("plan", "show what 'run' would run, what is cached and what is left out, and why");
    auto a = makeTurntableArgs();
    addTurntableOptions(*cmd, *a);
    return [a]() {
        engine::Progress progress(stderr);
        progress.quiet = true;
        auto result = turntable::runTurntables(turntableOptions(*a, true, &progress));
        if (turntableJson(*a)) std::cout << result.report.dump(2) << "\n";
        else std::cout << turntable::formatPlan(result.report);
        return result.exitStatus;
    };
}

}  // namespace heliograph::cli
