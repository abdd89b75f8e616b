// Progress of a run: a bar redrawn in place on a terminal, plain lines otherwise (logs, CI).
#pragma once

#include <cstdio>
#include <mutex>
#include <string>

namespace heliograph::engine {

class Progress {
public:
    // out: where to draw (stderr by default); bar: redraw one line (isatty) or print lines.
    explicit Progress(std::FILE* out = stderr, int bar = -1 /* -1: isatty(out) */);
    void setTotal(std::size_t total);
    void started(const std::string& what);
    // status: "ran", "cached", "failed", ...; seconds of work.
    void finished(const std::string& what, const std::string& status, double seconds);
    void message(const std::string& line);  // a line that must not be overwritten
    void done();
    bool quiet = false;

private:
    void drawBar(const std::string& what);
    std::FILE* out_;
    bool bar_;
    std::mutex mutex_;
    std::size_t total_ = 0, finished_ = 0;
    bool barShown_ = false;
};

}  // namespace heliograph::engine
