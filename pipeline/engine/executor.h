// The scheduler: pulls values through the graph on demand. For each node asked for:
//   already produced this run        -> reuse it (memoised; shared nodes run once per run)
//   persistent and in the cache       -> load it (verified; a corrupt entry is reported, discarded
//                                        and rebuilt)
//   otherwise                          -> obtain its inputs, take the key's lock (another process
//                                        building the same key makes this one wait, then read),
//                                        run it, save it
// Sinks (Publish) whose output is already in place are not run, and nothing upstream of them is
// touched: a run with nothing to do loads nothing and never creates a GPU device.
// Sinks run on `jobs` threads; GPU stages serialise on the GPU lane, CPU stages run in parallel.
// A failing node fails its consumers, never its siblings: one broken scene fails alone.
#pragma once

#include "pipeline/engine/graph.h"
#include "pipeline/engine/progress.h"

#include <nlohmann/json.hpp>

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <deque>
#include <vector>

namespace heliograph::engine {

enum class Status { Pending, Ran, Cached, LeftOut, Failed };
const char* statusName(Status s);

struct NodeRecord {
    NodeRecord() = default;
    NodeRecord(Status s, std::string why, double secs) : status(s), reason(std::move(why)), seconds(secs) {}
    Status status = Status::Pending;
    std::string reason;
    double seconds = 0.0;
    std::string error;         // for Failed: the message
    bool inputError = false;   // the failure is bad input (InputError), not an internal one
    std::vector<std::string> warnings;
};

struct ExecutorOptions {
    int jobs = 1;
    bool readOnly = false;  // plan: run what must run to decide (imports) but write nothing
    Progress* progress = nullptr;
    // A running node's own steps (StageContext::step), e.g. `render`'s frame lines.
    std::function<void(NodeId, const StepReport&)> onStep;
};

class Executor {
public:
    Executor(const Graph& graph, const ArtifactCache& cache, GpuContext& gpu, ExecutorOptions options);

    // The node's value (throws its error). Thread-safe.
    Value obtain(NodeId id);
    // The node's summary: from its cache entry without loading it when possible.
    nlohmann::json summary(NodeId id);

    // Brings every sink up to date on options.jobs threads. Never throws for a node's failure;
    // see record().
    void runSinks(const std::vector<NodeId>& sinks);
    // What runSinks would do, without doing it: statuses "ran" (would run), "cached".
    void predict(const std::vector<NodeId>& sinks);

    NodeRecord record(NodeId id) const;
    // Every graph node as a report object: {stage, <label group> | <group>s, status, reason,
    // seconds, key[, error][, warnings]}.
    nlohmann::json report() const;

    // Runs fn(i) for i in [0, n) on `jobs` threads.
    static void parallelFor(std::size_t n, int jobs, const std::function<void(std::size_t)>& fn);

private:
    struct Slot {
        enum class State { Idle, Busy, Done, Failed } state = State::Idle;
        Value value;
        std::exception_ptr error;
        NodeRecord record;
        bool damaged = false;  // its cache entry was found damaged this run
    };
    Value produce(NodeId id);
    Value tryLoad(NodeId id, bool& corrupt);
    std::shared_ptr<const ArtifactReader> artifactOf(NodeId id);
    std::string describe(NodeId id) const;
    void finish(NodeId id, NodeRecord record, Value value);
    void fail(NodeId id, std::exception_ptr error, const std::string& reason);

    const Graph& graph_;
    const ArtifactCache& cache_;
    GpuContext& gpu_;
    ExecutorOptions options_;
    mutable std::mutex mutex_;
    std::condition_variable changed_;
    Slot& slot(NodeId id);  // grows with the graph; call with mutex_ held
    std::deque<Slot> slots_;
};

}  // namespace heliograph::engine
