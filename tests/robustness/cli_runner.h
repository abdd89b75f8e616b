// Runs the real `heliograph` binary on one input with a deadline, the way a user or CI would, and
// checks the promises every refusal makes: exit status 2, one stderr line naming the file (and
// line:column where the message has one), nothing written where output was asked for.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace heliograph::robustness {

struct RunResult {
    int status = -1;         // exit status; -1 when killed by a signal or by the deadline
    int signal = 0;          // the signal that ended it, if any
    bool timedOut = false;   // killed because it ran past the deadline
    std::string out;         // everything written to stdout
    std::string err;         // everything written to stderr
    std::vector<std::string> errLines() const;  // stderr split on '\n', empty last line dropped
};

// The heliograph binary this test was built against (a compile definition).
std::filesystem::path heliographBinary();

// args:    argv[1..] (no shell: each element is one argument).
// timeout: the deadline; past it the process group is killed and timedOut is set. This is a
//          guard against hangs, not a speed assertion: it is generous on purpose.
// memoryLimitBytes: when not 0, the child's address space is capped (RLIMIT_AS), so an input
//          that makes it allocate what a header claims fails loudly instead of swapping. Ignored
//          under AddressSanitizer, whose shadow memory needs terabytes of address space.
// cwd:     the directory it runs in (empty: the test's own).
RunResult runHeliograph(const std::vector<std::string>& args,
                        std::chrono::seconds timeout = std::chrono::seconds(60),
                        std::uint64_t memoryLimitBytes = 0, const std::filesystem::path& cwd = {});

// A description of `r` for failure messages: status, signal, both streams (shortened).
std::string describe(const RunResult& r);

}  // namespace heliograph::robustness
