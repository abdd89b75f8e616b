// What a farm runs for an asset directory, read from the planner's report (`plan --json`, the same
// planner `run` uses): the environment bakes not yet in the cache (one task each, baked once
// however many scenes share them), the scenes whose work is not yet in the cache, cut into tasks
// of K scenes, and the scenes the planner already knows fail (their import), which need no task:
// the publish job's run reports them. A directory whose work is all cached gets no bake and no
// scene task; its publish job only copies from the cache.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace heliograph::turntable {

struct FarmBake {
    std::string key;          // the LoadEnvironment / SkyLight stage key
    std::string environment;  // "studio.hdr", "SkyLight"
    std::string scene;        // a scene lit by it that plans (the bake task runs its bakes only)
    std::vector<std::string> scenes;  // every scene lit by it
};

struct FarmPlan {
    std::vector<FarmBake> bakes;               // not in the cache
    std::vector<std::vector<std::string>> tasks;  // scene stems, K per task
    std::vector<std::string> cached;           // scenes with nothing to do but publish
    std::vector<std::string> failing;          // scenes the planner already sees fail (no task)
    std::size_t scenes = 0;
};

// plan: runTurntables(plan = true)'s report. chunk: scenes per task (>= 1).
FarmPlan farmPlan(const nlohmann::json& plan, std::size_t chunk);

}  // namespace heliograph::turntable
