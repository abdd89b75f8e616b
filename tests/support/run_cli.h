// Runs the built `heliograph` binary as a user would, capturing exit status, stdout and stderr.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace heliograph::test {

struct CliResult {
    int status = -1;  // exit status; -1 if it did not exit normally
    std::string out;
    std::string err;
    std::vector<std::string> errLines() const;
};

// `args` are passed through the shell unquoted: tests quote what needs it.
CliResult runHeliograph(const std::string& args);

}  // namespace heliograph::test
