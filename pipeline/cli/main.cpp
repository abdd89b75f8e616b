// heliograph: the command-line front end. Subcommands live in cmd_*.cpp; this file maps
// failures to exit statuses: 2 for bad input (one line naming the file), 1 for anything else.
#include <cstdio>
#include <filesystem>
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
    add(&heliograph::cli::registerSubmit);
    // A first word that names no command: say so, and list them (CLI11 would only say that a
    // subcommand is required).
    bool known = false;
    std::string names;
    for (auto* sub : app.get_subcommands({})) {
        names += (names.empty() ? "" : ", ") + sub->get_name();
        known = known || (argc > 1 && sub->check_name(argv[1]));
    }
    if (argc > 1 && argv[1][0] != '-' && !known) {
        std::fprintf(stderr, "heliograph: error: unknown command '%s' (commands: %s; see --help)\n", argv[1],
                     names.c_str());
        return 2;
    }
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
    } catch (const std::filesystem::filesystem_error& e) {
        // A path the user gave that cannot be written (no permission, a file where a directory
        // must go, a read-only file system) is their mistake: one line, exit 2.
        const auto c = e.code();
        if (c == std::errc::permission_denied || c == std::errc::not_a_directory ||
            c == std::errc::read_only_file_system || c == std::errc::is_a_directory) {
            std::fprintf(stderr, "heliograph: error: %s: %s\n", e.path1().c_str(), c.message().c_str());
            return 2;
        }
        std::fprintf(stderr, "heliograph: internal error: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "heliograph: internal error: %s\n", e.what());
        return 1;
    }
    return 1;
}
