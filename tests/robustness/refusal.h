// The shape of a refusal: "heliograph: error: FILE[:LINE:COL]: message" as the only stderr line,
// exit status 2, no output left behind, finished before the deadline.
#pragma once

#include "tests/robustness/cli_runner.h"

#include <filesystem>
#include <string>
#include <vector>

namespace heliograph::robustness {

// What the one diagnostic line says, split into its parts.
struct Diagnostic {
    std::string file;
    int line = 0;    // 0 when the message has no location
    int column = 0;
    std::string message;
};

enum class Location { Optional, Required };

// Checks `r` is a clean refusal naming `file` (and a line:column when `location` is Required);
// records gtest failures and returns what the line said.
Diagnostic expectRefusal(const RunResult& r, const std::filesystem::path& file,
                         Location location = Location::Optional);

// `heliograph inspect FILE [extra...]`, checked as a refusal that names `named` (default: FILE).
// Also checks nothing reached stdout: inspect prints nothing until the whole scene has loaded.
Diagnostic expectInspectRefuses(const std::filesystem::path& file, Location location = Location::Optional,
                                const std::vector<std::string>& extra = {},
                                const std::filesystem::path& named = {});

// `heliograph bake IMAGE -o OUT`, checked as a refusal naming IMAGE; OUT must not exist after.
Diagnostic expectBakeRefuses(const std::filesystem::path& image);

}  // namespace heliograph::robustness
