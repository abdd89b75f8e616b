#include "pipeline/turntable/farm_plan.h"

#include <map>
#include <set>

namespace heliograph::turntable {
using nlohmann::json;

namespace {

// The planner's reason for a stage that must be built: not a cached entry, not a cheap stage that
// only runs because something downstream does.
bool mustBuild(const json& stage) {
    return stage.value("status", "") == "ran" && stage.value("reason", "").rfind("would run: not in the cache", 0) == 0;
}

std::vector<std::string> scenesOf(const json& stage) {
    if (stage.contains("scenes")) return stage["scenes"].get<std::vector<std::string>>();
    if (stage.contains("scene")) return {stage["scene"].get<std::string>()};
    return {};
}

bool isBake(const std::string& stage) { return stage == "LoadEnvironment" || stage == "SkyLight"; }

}  // namespace

FarmPlan farmPlan(const json& plan, std::size_t chunk) {
    FarmPlan f;
    std::set<std::string> planned, work;
    std::vector<std::string> order;  // the planner's scene order (discovery's, sorted)
    for (const auto& s : plan.at("scenes")) {
        const std::string stem = s.at("stem");
        ++f.scenes;
        if (s.value("status", "") == "failed") f.failing.push_back(stem);
        else planned.insert(stem), order.push_back(stem);
    }
    for (const auto& st : plan.at("stages")) {
        if (!mustBuild(st)) continue;
        const std::string stage = st.at("stage");
        const auto scenes = scenesOf(st);
        for (const auto& s : scenes) work.insert(s);
        if (!isBake(stage)) continue;
        FarmBake b{st.at("key"), st.value("environment", ""), "", {}};
        for (const auto& s : scenes)
            if (planned.count(s)) b.scenes.push_back(s);
        if (b.scenes.empty()) continue;
        b.scene = b.scenes.front();
        f.bakes.push_back(std::move(b));
    }
    chunk = std::max<std::size_t>(1, chunk);
    for (const auto& stem : order) {
        if (!work.count(stem)) {
            f.cached.push_back(stem);
            continue;
        }
        if (f.tasks.empty() || f.tasks.back().size() == chunk) f.tasks.emplace_back();
        f.tasks.back().push_back(stem);
    }
    return f;
}

}  // namespace heliograph::turntable
