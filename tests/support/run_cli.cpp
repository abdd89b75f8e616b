#include "tests/support/run_cli.h"

#include "tests/support/test_paths.h"

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace heliograph::test {
namespace {
std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}
}  // namespace

std::vector<std::string> CliResult::errLines() const {
    std::vector<std::string> lines;
    std::istringstream in(err);
    for (std::string line; std::getline(in, line);)
        if (!line.empty()) lines.push_back(line);
    return lines;
}

CliResult runHeliograph(const std::string& args) {
    auto dir = std::filesystem::temp_directory_path() / ("heliograph-cli-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    auto out = dir / "stdout", err = dir / "stderr";
    std::string cmd = std::string("XDG_RUNTIME_DIR=/tmp ") + HELIOGRAPH_BINARY + " " + args + " > " + out.string() +
                      " 2> " + err.string() + " < /dev/null";
    int raw = std::system(cmd.c_str());
    CliResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
}

}  // namespace heliograph::test
