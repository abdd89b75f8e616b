// A stage: a pure function of its inputs and parameters. The engine runs stages it knows nothing
// about by name: it asks each for its pins, its key material (describe), and, for stages whose
// output is kept, how to write that output as bytes and read it back (save / load).
//
// Rules every stage follows (they are what makes caching safe):
//  - describe() names every parameter that can change the output, the SPIR-V modules run, and
//    the version of the artifact format; the engine adds the stage name, version and input keys.
//  - run() reads only its inputs, its parameters and the files whose content hashes describe()
//    named. No clock, no environment variable, no global state reaches the output.
//  - save() writes bytes only: KTX2 / EXR / PNG / JSON / binary scene data. GPU handles are
//    transient and never serialised (the seed's save bug); load() reads and re-uploads.
#pragma once

#include "pipeline/engine/artifact_cache.h"
#include "pipeline/engine/gpu_context.h"
#include "pipeline/engine/stage_key.h"
#include "pipeline/engine/value.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <string>
#include <typeinfo>
#include <vector>

namespace heliograph::engine {

// An input pin: a typed value, or (artifact = true) the producer's cache entry itself, for
// consumers that copy files (Publish) and need no decoded value.
struct PinSpec {
    std::string name;
    const std::type_info* type = nullptr;  // for artifact pins: ArtifactReader
    bool optional = false;                 // may be left unwired (e.g. RenderScene's environment)
    bool artifact = false;
};

template <typename T>
PinSpec pin(std::string name, bool optional = false) {
    return PinSpec{std::move(name), &typeid(T), optional, false};
}
inline PinSpec artifactPin(std::string name, bool optional = false) {
    return PinSpec{std::move(name), &typeid(ArtifactReader), optional, true};
}

class Inputs {
public:
    explicit Inputs(std::vector<Value> values) : values_(std::move(values)) {}
    std::size_t size() const { return values_.size(); }
    bool wired(std::size_t i) const { return i < values_.size() && !values_[i].empty(); }
    template <typename T>
    std::shared_ptr<const T> get(std::size_t i) const {
        return i < values_.size() ? values_[i].get<T>() : nullptr;
    }
    const ArtifactReader* artifact(std::size_t i) const { return get<ArtifactReader>(i).get(); }

private:
    std::vector<Value> values_;
};

// A long stage's own progress (frame 3 of 36), for whoever shows progress.
struct StepReport {
    std::uint32_t done = 0, total = 0;
    double milliseconds = 0.0;  // what the step cost (e.g. a frame's GPU time)
};

// What a running stage may use besides its inputs: the GPU (created on first use) and the cache
// (for stages that read other entries through artifact pins, already resolved by the engine).
struct StageContext {
    GpuContext* gpu = nullptr;
    const ArtifactCache* cache = nullptr;
    // Non-fatal findings a stage wants in the report (a repaired pixel count, a missing texture).
    std::function<void(const std::string&)> warn = [](const std::string&) {};
    std::string key{};  // this node's key (a sink records it beside its output, see upToDate)
    // The entry being built for a persistent stage's output, so it can write its files while it
    // runs (a turntable's frames, one at a time) instead of holding them for save(); null when
    // nothing is kept (plan).
    ArtifactWriter* output = nullptr;
    std::function<void(const StepReport&)> step = [](const StepReport&) {};
};

class Stage {
public:
    virtual ~Stage() = default;

    virtual std::string name() const = 0;  // the stage kind: "LoadEnvironment", "RenderScene"
    virtual std::uint32_t version() const = 0;
    virtual std::vector<PinSpec> inputPins() const { return {}; }
    virtual const std::type_info& outputType() const = 0;
    virtual void describe(KeyBuilder& key) const = 0;

    virtual Value run(const Inputs& inputs, StageContext& ctx) const = 0;
    virtual bool usesGpu() const { return false; }  // run/load hold the GPU lane

    // Kept outputs: written to the cache after run (save may add to what run already wrote into
    // StageContext::output), read back (verified) instead of running.
    virtual bool persistent() const { return false; }
    virtual void save(const Value&, ArtifactWriter&, StageContext&) const {}
    virtual Value load(const ArtifactReader&, StageContext&) const { return {}; }
    // Small facts about the output the planner reads without loading it (kept as summary.json).
    virtual nlohmann::json summarize(const Value&) const { return nullptr; }

    // Sinks whose output lives outside the cache (Publish): whether the output for `key` is
    // already in place, so the sink and everything only it needs can be skipped.
    virtual bool upToDate(const std::string& key) const { (void)key; return false; }
};

}  // namespace heliograph::engine
