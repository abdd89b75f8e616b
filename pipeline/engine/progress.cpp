#include "pipeline/engine/progress.h"

#include <fmt/format.h>

#include <unistd.h>

namespace heliograph::engine {

Progress::Progress(std::FILE* out, int bar) : out_(out), bar_(bar < 0 ? ::isatty(::fileno(out)) != 0 : bar != 0) {}

void Progress::setTotal(std::size_t total) {
    std::lock_guard lock(mutex_);
    total_ = total;
}

void Progress::drawBar(const std::string& what) {
    constexpr int kWidth = 30;
    int filled = total_ ? int(kWidth * finished_ / total_) : 0;
    std::string line = fmt::format("\r[{}{}] {}/{} {}", std::string(filled, '#'), std::string(kWidth - filled, '.'),
                                   finished_, total_, what.substr(0, 60));
    fmt::print(out_, "{:<110}", line);
    std::fflush(out_);
    barShown_ = true;
}

void Progress::started(const std::string& what) {
    if (quiet) return;
    std::lock_guard lock(mutex_);
    if (bar_) drawBar(what);
}

void Progress::finished(const std::string& what, const std::string& status, double seconds) {
    if (quiet) return;
    std::lock_guard lock(mutex_);
    ++finished_;
    if (bar_) drawBar(fmt::format("{} {}", status, what));
    else fmt::print(out_, "heliograph: {:<6} {} ({:.2f} s)\n", status, what, seconds);
}

void Progress::message(const std::string& line) {
    if (quiet) return;
    std::lock_guard lock(mutex_);
    if (bar_ && barShown_) fmt::print(out_, "\r{:<110}\r", "");
    fmt::print(out_, "{}\n", line);
    std::fflush(out_);
}

void Progress::done() {
    if (quiet) return;
    std::lock_guard lock(mutex_);
    if (bar_ && barShown_) fmt::print(out_, "\n");
    barShown_ = false;
}

}  // namespace heliograph::engine
