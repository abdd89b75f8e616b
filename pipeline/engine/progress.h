// Progress of a run, for the person watching it:
//   live (stdout and stderr both terminals): one line on stderr redrawn in place: a bar, scenes
//     done / total, stages done / total, the stage running now, elapsed time and an ETA;
//   JSON lines (--json): one object per event on stderr ("started", "finished", "message",
//     "done") with the same counts, for a program watching the run;
//   quiet otherwise (stdout piped or redirected: logs and CI get the summary only).
// The ETA is the mean wall time of the stages that ran so far times the stages left.
#pragma once

#include <chrono>
#include <cstdio>
#include <mutex>
#include <set>
#include <string>

namespace heliograph::engine {

class Progress {
public:
    enum class Mode { Quiet, Live, JsonLines };
    // Live when stdout and `out` are terminals, else Quiet; JsonLines when `json`.
    static Mode modeFor(bool json, std::FILE* out = stderr);

    explicit Progress(std::FILE* out = stderr, Mode mode = modeFor(false));
    void setTotal(std::size_t stages);
    // Scenes are counted as they finish their sink stage: a finished `what` that starts with
    // "<sinkStage> " completes one scene.
    void countScenes(std::size_t scenes, std::string sinkStage);
    void started(const std::string& what);
    // status: "ran", "cached", "failed", ...; seconds of work.
    void finished(const std::string& what, const std::string& status, double seconds);
    void message(const std::string& line);  // a line that must not be overwritten (a warning)
    void done();
    Mode mode() const { return mode_; }
    bool quiet = false;  // silences every mode

private:
    void drawLine();
    void emit(const char* event, const std::string& what, const std::string& status, double seconds);
    double elapsed() const;
    double eta() const;  // seconds; < 0 when unknown
    std::FILE* out_;
    Mode mode_;
    std::mutex mutex_;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    std::size_t total_ = 0, finished_ = 0, ran_ = 0;
    double ranSeconds_ = 0;
    std::size_t scenes_ = 0, scenesDone_ = 0;
    std::string sinkStage_;
    std::multiset<std::string> running_;
    std::string latest_;
    bool lineShown_ = false;
};

}  // namespace heliograph::engine
