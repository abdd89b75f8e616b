// The text of `heliograph plan` and of the summary after `heliograph run`, from report.json.
#include "pipeline/turntable/turntable_run.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace heliograph::turntable {
using nlohmann::json;

namespace {
std::string who(const json& st) {
    std::string w = st.value("environment", "");
    std::string sc = st.value("scene", "");
    if (st.contains("scenes")) sc = fmt::format("{} scenes", st["scenes"].size());
    if (!w.empty() && !sc.empty()) return w + " (" + sc + ")";
    return w.empty() ? sc : w;
}
}  // namespace

// Outputs in OUT whose scene is gone: kept (and said), or removed by --prune.
std::string staleText(const json& r) {
    if (!r.contains("stale") || r["stale"].empty()) return "";
    std::string out = "stale outputs in " + r.value("out", "") + ":\n";
    for (const auto& s : r["stale"])
        out += fmt::format("  {:<7} {:<20} {}\n", s.value("status", ""), s.value("stem", ""), s.value("reason", ""));
    return out;
}

std::string formatPlan(const json& r) {
    std::string out;
    std::string only;
    if (r.contains("only")) only = fmt::format(", --only {}", fmt::join(r["only"].get<std::vector<std::string>>(), ","));
    out += fmt::format("scenes in {} ({}{}):\n", r.value("dir", ""), r["scenes"].size(), only);
    for (const auto& s : r["scenes"]) {
        out += fmt::format("  {:<20} {}", s.value("stem", ""), s.value("file", ""));
        if (s.contains("environment")) {
            out += "  environment: " + s["environment"].get<std::string>();
            const std::string origin = s.value("environment_origin", "");
            if (!origin.empty()) out += " (" + origin + ")";
        }
        if (s.contains("error")) out += "\n      error: " + s["error"].get<std::string>();
        out += "\n";
    }
    if (!r["not_scenes"].empty()) {
        out += "not scenes:\n";
        for (const auto& n : r["not_scenes"]) out += fmt::format("  {}: {}\n", n.value("file", ""), n.value("reason", ""));
    }
    out += "stages:\n";
    for (const auto& st : r["stages"]) {
        std::string status = st.value("status", "");
        if (status == "left-out") continue;
        if (status == "ran") status = "run";
        out += fmt::format("  {:<7} {:<16} {:<28} {}\n", status, st.value("stage", ""), who(st), st.value("reason", ""));
    }
    out += "left out:\n";
    for (const auto& st : r["stages"])
        if (st.value("status", "") == "left-out")
            out += fmt::format("  {:<16} {:<28} {}\n", st.value("stage", ""), who(st), st.value("reason", ""));
    out += staleText(r);
    return out;
}

std::string formatSummary(const json& r) {
    std::string out;
    const json& s = r["summary"];
    for (const auto& sc : r["scenes"]) {
        if (sc.value("status", "") == "failed")
            out += fmt::format("  FAILED {}: {}\n", sc.value("stem", ""), sc.value("error", ""));
        else
            out += fmt::format("  ok     {:<20} -> {}\n", sc.value("stem", ""), sc.value("output", ""));
    }
    out += staleText(r);
    out += fmt::format("{} scenes ({} ok, {} failed); stages: {} ran, {} cached, {} left out, {} failed; {:.2f} s{}\n",
                       s.value("scenes", 0), s.value("scenes_ok", 0), s.value("scenes_failed", 0), s.value("ran", 0),
                       s.value("cached", 0), s.value("left_out", 0), s.value("failed", 0), r.value("wall_seconds", 0.0),
                       r.value("gpu_device_created", false) ? "" : " (no GPU device created)");
    return out;
}

}  // namespace heliograph::turntable
