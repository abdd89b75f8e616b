#include "pipeline/engine/progress.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>

namespace heliograph::engine {

Progress::Mode Progress::modeFor(bool json, std::FILE* out) {
    if (json) return Mode::JsonLines;
    return ::isatty(STDOUT_FILENO) && ::isatty(::fileno(out)) ? Mode::Live : Mode::Quiet;
}

Progress::Progress(std::FILE* out, Mode mode) : out_(out), mode_(mode) {}

void Progress::setTotal(std::size_t total) {
    std::lock_guard lock(mutex_);
    total_ = total;
}

void Progress::countScenes(std::size_t scenes, std::string sinkStage) {
    std::lock_guard lock(mutex_);
    scenes_ = scenes;
    sinkStage_ = std::move(sinkStage) + " ";
}

double Progress::elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

double Progress::eta() const {
    if (total_ == 0) return -1.0;  // the graph is not built yet (scenes still importing)
    if (total_ <= finished_) return 0.0;
    if (ran_ == 0) return -1.0;
    return ranSeconds_ / double(ran_) * double(total_ - finished_);
}

namespace {
std::string duration(double s) {
    if (s < 0) return "?";
    if (s < 60) return fmt::format("{:.0f} s", s);
    return fmt::format("{}:{:02d}", int(s) / 60, int(s) % 60);
}
}  // namespace

void Progress::drawLine() {
    constexpr int kWidth = 20;
    const int filled = total_ ? int(kWidth * finished_ / total_) : 0;
    std::string now = running_.empty() ? latest_ : *running_.rbegin();
    if (now.size() > 40) now = now.substr(0, 39) + "~";
    std::string line = fmt::format("\r[{}{}] ", std::string(filled, '#'), std::string(kWidth - filled, '.'));
    if (scenes_) line += fmt::format("scenes {}/{}  ", scenesDone_, scenes_);
    line += fmt::format("stages {}/{}  {}  {} elapsed, ETA {}", finished_, total_, now, duration(elapsed()),
                        duration(eta()));
    fmt::print(out_, "{:<118}", line);
    std::fflush(out_);
    lineShown_ = true;
}

void Progress::emit(const char* event, const std::string& what, const std::string& status, double seconds) {
    nlohmann::json j = {{"event", event},
                        {"stages_done", finished_},
                        {"stages_total", total_},
                        {"scenes_done", scenesDone_},
                        {"scenes_total", scenes_},
                        {"elapsed_s", elapsed()}};
    if (!what.empty()) j[std::string(event) == "message" ? "message" : "stage"] = what;
    if (!status.empty()) j["status"] = status, j["seconds"] = seconds;
    if (const double e = eta(); e >= 0) j["eta_s"] = e;
    fmt::print(out_, "{}\n", j.dump());
    std::fflush(out_);
}

void Progress::started(const std::string& what) {
    if (quiet || mode_ == Mode::Quiet) return;
    std::lock_guard lock(mutex_);
    running_.insert(what);
    if (mode_ == Mode::Live) drawLine();
    else emit("started", what, "", 0.0);
}

void Progress::finished(const std::string& what, const std::string& status, double seconds) {
    std::lock_guard lock(mutex_);
    ++finished_;
    if (status == "ran") ++ran_, ranSeconds_ += seconds;
    if (auto it = running_.find(what); it != running_.end()) running_.erase(it);
    latest_ = status + " " + what;
    if (!sinkStage_.empty() && what.rfind(sinkStage_, 0) == 0) ++scenesDone_;
    if (quiet || mode_ == Mode::Quiet) return;
    if (mode_ == Mode::Live) drawLine();
    else emit("finished", what, status, seconds);
}

void Progress::message(const std::string& line) {
    if (quiet) return;
    std::lock_guard lock(mutex_);
    if (mode_ == Mode::JsonLines) return emit("message", line, "", 0.0);
    // Warnings are printed in every mode: they are not progress.
    if (mode_ == Mode::Live && lineShown_) fmt::print(out_, "\r{:<118}\r", "");
    fmt::print(out_, "{}\n", line);
    std::fflush(out_);
    if (mode_ == Mode::Live && lineShown_) drawLine();
}

void Progress::done() {
    std::lock_guard lock(mutex_);
    // Stages the executor never visited (their consumers were up to date) had nothing to do.
    finished_ = std::max(finished_, total_);
    scenesDone_ = std::max(scenesDone_, scenes_);
    if (quiet || mode_ == Mode::Quiet) return;
    if (mode_ == Mode::JsonLines) return emit("done", "", "", 0.0);
    if (lineShown_) fmt::print(out_, "\n");
    lineShown_ = false;
}

}  // namespace heliograph::engine
