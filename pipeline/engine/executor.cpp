#include "pipeline/engine/executor.h"

#include "pipeline/core/error.h"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <thread>

namespace heliograph::engine {
using nlohmann::json;

namespace {
double since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

std::string messageOf(const std::exception_ptr& e, bool* input) {
    try {
        std::rethrow_exception(e);
    } catch (const InputError& x) {
        if (input) *input = true;
        return x.what();
    } catch (const std::exception& x) {
        if (input) *input = false;
        return x.what();
    } catch (...) {
        if (input) *input = false;
        return "unknown error";
    }
}

// An input failure propagated to a consumer keeps the root cause's message and class.
struct UpstreamFailure {
    std::exception_ptr root;
};
}  // namespace

const char* statusName(Status s) {
    switch (s) {
        case Status::Pending: return "pending";
        case Status::Ran: return "ran";
        case Status::Cached: return "cached";
        case Status::LeftOut: return "left-out";
        case Status::Failed: return "failed";
    }
    return "?";
}

Executor::Executor(const Graph& graph, const ArtifactCache& cache, GpuContext& gpu, ExecutorOptions options)
    : graph_(graph), cache_(cache), gpu_(gpu), options_(options) {}

Executor::Slot& Executor::slot(NodeId id) {
    while (slots_.size() <= id) slots_.emplace_back();
    return slots_[id];
}

NodeRecord Executor::record(NodeId id) const {
    std::lock_guard lock(mutex_);
    return id < slots_.size() ? slots_[id].record : NodeRecord{};
}

std::string Executor::describe(NodeId id) const {
    const Node& n = graph_.node(id);
    std::string who;
    for (const auto& [group, names] : n.labels) {
        if (names.empty()) continue;
        if (!who.empty()) who += " / ";
        who += names.size() == 1 ? names[0] : fmt::format("{} {}s", names.size(), group);
    }
    return who.empty() ? n.stage->name() : n.stage->name() + " " + who;
}

void Executor::finish(NodeId id, NodeRecord record, Value value) {
    std::string what = describe(id);
    {
        std::lock_guard lock(mutex_);
        Slot& s = slot(id);
        record.warnings.insert(record.warnings.begin(), s.record.warnings.begin(), s.record.warnings.end());
        s.record = std::move(record);
        s.value = std::move(value);
        s.state = Slot::State::Done;
    }
    changed_.notify_all();
    if (options_.progress) {
        auto r = this->record(id);
        options_.progress->finished(what, statusName(r.status), r.seconds);
    }
}

void Executor::fail(NodeId id, std::exception_ptr error, const std::string& reason) {
    bool input = false;
    std::string msg = messageOf(error, &input);
    {
        std::lock_guard lock(mutex_);
        Slot& s = slot(id);
        s.state = Slot::State::Failed;
        s.error = error;
        s.record.status = Status::Failed;
        s.record.reason = reason;
        s.record.error = msg;
        s.record.inputError = input;
    }
    changed_.notify_all();
    if (options_.progress) options_.progress->finished(describe(id) + ": " + msg, "failed", 0.0);
}

Value Executor::obtain(NodeId id) {
    {
        std::unique_lock lock(mutex_);
        for (;;) {
            Slot& s = slot(id);
            if (s.state == Slot::State::Done) return s.value;
            if (s.state == Slot::State::Failed) std::rethrow_exception(s.error);
            if (s.state == Slot::State::Idle) {
                s.state = Slot::State::Busy;
                break;
            }
            changed_.wait(lock);
        }
    }
    if (options_.progress) options_.progress->started(describe(id));
    try {
        return produce(id);
    } catch (const UpstreamFailure& up) {
        fail(id, up.root, "an input failed");
        std::rethrow_exception(up.root);
    } catch (...) {
        fail(id, std::current_exception(), "error");
        throw;
    }
}

Value Executor::tryLoad(NodeId id, bool& corrupt) {
    const Node& n = graph_.node(id);
    auto stage = n.stage;
    const std::string key = n.key;
    // The device first, outside the catch below: failing to create it (a --device that matches
    // nothing) says nothing about the entry, which must not be taken for damaged and discarded.
    if (stage->usesGpu()) (void)gpu_.device();
    try {
        auto reader = cache_.open(key);
        if (!reader) return {};
        StageContext ctx{&gpu_, &cache_};
        std::unique_lock<std::mutex> lane;
        if (stage->usesGpu()) lane = std::unique_lock(gpu_.lane());
        return stage->load(*reader, ctx);
    } catch (const std::exception& e) {
        // Never use a damaged entry: say so, remove it, rebuild.
        corrupt = true;
        std::string msg = fmt::format("warning: {}: cache entry {} is damaged ({}); rebuilding it", describe(id),
                                      key.substr(0, 12), e.what());
        if (options_.progress) options_.progress->message(msg);
        {
            std::lock_guard lock(mutex_);
            slot(id).record.warnings.push_back(msg);
        }
        if (!options_.readOnly) cache_.discard(key);
        return {};
    }
}

Value Executor::produce(NodeId id) {
    const Node& node = graph_.node(id);
    const auto stage = node.stage;
    const auto inputs = node.inputs;
    const std::string key = node.key, keyText = node.keyText;
    const auto pins = stage->inputPins();
    const bool keep = stage->persistent();

    bool corrupt = false;
    if (keep && cache_.contains(key)) {
        auto start = std::chrono::steady_clock::now();
        Value v;
        {
            FileLock shared = options_.readOnly ? FileLock() : cache_.lockShared(key);
            v = tryLoad(id, corrupt);
        }
        if (!v.empty()) {
            finish(id, {Status::Cached, "in cache", since(start)}, v);
            return v;
        }
    }

    std::vector<Value> in;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        if (!inputs[i]) {
            in.emplace_back();
            continue;
        }
        try {
            if (pins[i].artifact) in.push_back(Value::of<ArtifactReader>(artifactOf(*inputs[i])));
            else in.push_back(obtain(*inputs[i]));
        } catch (...) {
            throw UpstreamFailure{std::current_exception()};
        }
    }

    FileLock exclusive;
    if (keep && !options_.readOnly) {
        // Two processes never build one key at once: the second waits here, then reads.
        exclusive = cache_.lock(key);
        if (cache_.contains(key)) {
            auto start = std::chrono::steady_clock::now();
            Value v = tryLoad(id, corrupt);
            if (!v.empty()) {
                finish(id, {Status::Cached, "built meanwhile by another process", since(start)}, v);
                return v;
            }
        }
    }

    auto start = std::chrono::steady_clock::now();
    std::vector<std::string> warnings;
    std::mutex warnMutex;
    StageContext ctx{&gpu_, &cache_, [&](const std::string& w) {
                         std::lock_guard l(warnMutex);
                         warnings.push_back(w);
                     }, key};
    if (options_.onStep) ctx.step = [&, id](const StepReport& r) { options_.onStep(id, r); };
    Value v;
    {
        std::unique_lock<std::mutex> lane;
        if (stage->usesGpu()) lane = std::unique_lock(gpu_.lane());
        // The entry exists while the stage runs, so it can write its files as it goes.
        std::unique_ptr<ArtifactWriter> writer = keep && !options_.readOnly ? cache_.create(key) : nullptr;
        ctx.output = writer.get();
        v = stage->run(Inputs(std::move(in)), ctx);
        if (writer) {
            stage->save(v, *writer, ctx);
            json summary = stage->summarize(v);
            if (!summary.is_null()) writer->write("summary.json", summary.dump(1) + "\n");
            cache_.commit(*writer, {{"stage", stage->name()}, {"version", stage->version()}, {"key_text", keyText}});
        }
    }
    {
        std::lock_guard lock(mutex_);
        corrupt = corrupt || slot(id).damaged;
    }
    std::string reason = !keep                ? "not kept in the cache: runs when its consumers need it"
                         : corrupt            ? "cache entry was damaged: rebuilt"
                         : options_.readOnly ? "not in the cache (run in memory to plan)"
                                              : "not in the cache";
    NodeRecord rec{Status::Ran, reason, since(start)};
    rec.warnings = std::move(warnings);
    finish(id, std::move(rec), v);
    return v;
}

std::shared_ptr<const ArtifactReader> Executor::artifactOf(NodeId id) {
    const Node& n = graph_.node(id);
    const std::string key = n.key;
    auto openVerified = [&]() -> std::shared_ptr<const ArtifactReader> {
        auto r = cache_.open(key);
        if (!r) return nullptr;
        for (const auto& f : r->files()) (void)r->read(f);  // whole entry checked before use
        return std::make_shared<const ArtifactReader>(std::move(*r));
    };
    bool produced;
    {
        std::lock_guard lock(mutex_);
        produced = slot(id).state == Slot::State::Done;
    }
    if (!produced) {
        auto start = std::chrono::steady_clock::now();
        try {
            FileLock shared = cache_.lockShared(key);
            if (auto r = openVerified()) {
                std::lock_guard lock(mutex_);
                Slot& s = slot(id);
                // Its files are used as they are; the value itself is never loaded.
                if (s.state == Slot::State::Idle && s.record.status == Status::Pending)
                    s.record = {Status::Cached, "in cache (files used directly)", since(start)};
                return r;
            }
        } catch (const CorruptEntry& e) {
            std::string msg = fmt::format("warning: {}: {}; rebuilding it", describe(id), e.what());
            if (options_.progress) options_.progress->message(msg);
            {
                std::lock_guard lock(mutex_);
                slot(id).record.warnings.push_back(msg);
                slot(id).damaged = true;
            }
            cache_.discard(key);
        }
    }
    obtain(id);
    auto r = openVerified();
    if (!r) throw std::runtime_error(describe(id) + ": artifact missing right after it was saved");
    return r;
}

json Executor::summary(NodeId id) {
    const Node& n = graph_.node(id);
    auto stage = n.stage;
    const std::string key = n.key;
    {
        std::lock_guard lock(mutex_);
        Slot& s = slot(id);
        if (s.state == Slot::State::Done) return stage->summarize(s.value);
    }
    if (stage->persistent() && cache_.contains(key)) {
        try {
            auto start = std::chrono::steady_clock::now();
            auto r = cache_.open(key);
            if (r && r->has("summary.json")) {
                json j = json::parse(r->readText("summary.json"));
                std::lock_guard lock(mutex_);
                Slot& s = slot(id);
                if (s.state == Slot::State::Idle && s.record.status == Status::Pending)
                    s.record = {Status::Cached, "in cache (summary read; output not loaded)", since(start)};
                return j;
            }
        } catch (const std::exception&) {
            // Fall through: obtain() will find the damage, report it and rebuild.
        }
    }
    return stage->summarize(obtain(id));
}

void Executor::parallelFor(std::size_t n, int jobs, const std::function<void(std::size_t)>& fn) {
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (std::size_t i; (i = next++) < n;) fn(i);
    };
    int threads = std::max(1, std::min<int>(jobs, int(n)));
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
}

void Executor::runSinks(const std::vector<NodeId>& sinks) {
    parallelFor(sinks.size(), options_.jobs, [&](std::size_t i) {
        NodeId id = sinks[i];
        const Node& n = graph_.node(id);
        if (n.stage->upToDate(n.key)) {
            {
                std::lock_guard lock(mutex_);
                Slot& s = slot(id);
                s.record = {Status::Cached, "output already in place", 0.0};
                s.state = Slot::State::Done;
            }
            if (options_.progress) options_.progress->finished(describe(id), "cached", 0.0);
            return;
        }
        try {
            obtain(id);
        } catch (...) {
            // Recorded on the node; siblings carry on.
        }
    });
}

void Executor::predict(const std::vector<NodeId>& sinks) {
    std::vector<bool> seen(graph_.size(), false);
    std::function<void(NodeId)> visit = [&](NodeId id) {
        if (seen[id]) return;
        seen[id] = true;
        const Node& n = graph_.node(id);
        bool inCache = n.stage->persistent() && cache_.contains(n.key);
        {
            std::lock_guard lock(mutex_);
            Slot& s = slot(id);
            if (inCache) {
                s.record = {Status::Cached, "in cache", 0.0};
                return;
            }
            s.record = {Status::Ran, n.stage->persistent() ? "would run: not in the cache" : "would run: needed downstream",
                        0.0};
        }
        for (const auto& in : n.inputs)
            if (in) visit(*in);
    };
    for (NodeId id : sinks) {
        const Node& n = graph_.node(id);
        if (n.stage->upToDate(n.key)) {
            std::lock_guard lock(mutex_);
            slot(id).record = {Status::Cached, "output already in place", 0.0};
            seen[id] = true;
            continue;
        }
        visit(id);
    }
}

json Executor::report() const {
    json out = json::array();
    auto labels = [](json& j, const NodeLabels& l) {
        for (const auto& [group, names] : l) {
            if (names.size() == 1) j[group] = names[0];
            else if (names.size() > 1) j[group + "s"] = names;
        }
    };
    std::lock_guard lock(mutex_);
    for (NodeId id = 0; id < graph_.size(); ++id) {
        const Node& n = graph_.node(id);
        NodeRecord r = id < slots_.size() ? slots_[id].record : NodeRecord{};
        json j = {{"stage", n.stage->name()}};
        labels(j, n.labels);
        if (r.status == Status::Pending) {
            r.status = Status::Cached;
            r.reason = n.stage->persistent() && cache_.contains(n.key)
                           ? "in cache; not needed: its consumers are up to date"
                           : "not needed: its consumers are up to date";
        }
        j["status"] = statusName(r.status);
        j["reason"] = r.reason;
        j["seconds"] = r.seconds;
        j["key"] = n.key;
        if (!r.error.empty()) j["error"] = r.error;
        if (!r.warnings.empty()) j["warnings"] = r.warnings;
        out.push_back(std::move(j));
    }
    return out;
}

}  // namespace heliograph::engine
