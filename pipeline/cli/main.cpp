// heliograph: the command-line front end. Subcommands live in cmd_*.cpp; this file maps
// failures to exit statuses: 2 for bad input (one line naming the file), 1 for anything else.
#include <cstdio>
#include <map>

#include "pipeline/cli/commands.h"
#include "pipeline/core/error.h"
#include "pipeline/core/version.h"

int main(int argc, char** argv) {
    CLI::App app{
        "heliograph: bakes image-based lighting from HDR environments and renders PBR turntables of "
        "USD and glTF scenes on Vulkan (lavapipe by default)."};
    app.require_subcommand(1);
    app.set_version_flag("--version", std::string("heliograph ") + heliograph::kVersion);
    // A usage mistake is bad input like any other: one line, naming the option, exit status 2
    // (CLI11's default adds a second "Run with --help" line).
    app.failure_message([](const CLI::App*, const CLI::Error& e) {
        return std::string("heliograph: error: ") + e.what() + " (see --help)\n";
    });
    std::map<CLI::App*, heliograph::cli::Command> commands;
    auto add = [&](heliograph::cli::Command (*reg)(CLI::App&)) {
        std::size_t before = app.get_subcommands({}).size();
        auto cmd = reg(app);
        commands[app.get_subcommands({})[before]] = std::move(cmd);
    };
    add(&heliograph::cli::registerBake);
    add(&heliograph::cli::registerDoctor);
    add(&heliograph::cli::registerInspect);
    add(&heliograph::cli::registerReport);
    add(&heliograph::cli::registerRender);
    add(&heliograph::cli::registerRun);
    add(&heliograph::cli::registerPlan);
    add(&heliograph::cli::registerCache);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        int code = app.exit(e);
        // Usage mistakes are bad input (2); --help and --version are successes (0).
        return code == 0 ? 0 : 2;
    }
    try {
        for (auto& [sub, run] : commands)
            if (sub->parsed()) return run();
    } catch (const heliograph::InputError& e) {
        std::fprintf(stderr, "heliograph: error: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "heliograph: internal error: %s\n", e.what());
        return 1;
    }
    return 1;
}
