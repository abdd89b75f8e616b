#include "stages/publish/run_report.h"

#include "pipeline/core/atomic_file.h"

#include <fmt/format.h>

#include <map>

namespace heliograph::publish {
using nlohmann::json;

namespace {
std::string escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out.push_back(c);
        }
    }
    return out;
}

std::string sceneOf(const json& st) {
    if (st.contains("scene")) return st["scene"];
    return "";
}
}  // namespace

void writeRunReport(const std::filesystem::path& outDir, const json& report) {
    std::filesystem::create_directories(outDir);
    writeFileAtomic(outDir / "report.json", report.dump(2) + "\n");
}

std::string indexHtml(const json& report) {
    // Per-scene stage rows, for the table under each sheet.
    std::map<std::string, std::vector<json>> byScene;
    std::vector<json> shared;
    for (const auto& st : report.value("stages", json::array())) {
        std::string s = sceneOf(st);
        (s.empty() ? shared : byScene[s]).push_back(st);
    }
    const json& sum = report.value("summary", json::object());
    std::string h;
    h += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>heliograph turntables</title>\n";
    h += "<style>body{font:14px/1.4 system-ui,sans-serif;margin:2em;background:#1d1f21;color:#ddd}"
         "h1{font-size:20px}h2{font-size:16px;margin-top:2em}img{max-width:100%;border:1px solid #444}"
         "table{border-collapse:collapse;margin:.5em 0}td,th{padding:2px 10px;border-bottom:1px solid #333;"
         "text-align:left}.ran{color:#f0c674}.cached{color:#8abeb7}.left-out{color:#888}.failed{color:#cc6666}"
         ".err{color:#cc6666;white-space:pre-wrap}</style></head><body>\n";
    h += "<h1>heliograph turntables</h1>\n";
    h += fmt::format("<p>{} scenes: {} ok, {} failed. Stages: {} ran, {} cached, {} left out, {} failed. "
                     "Wall time {:.2f} s. Cache: {}</p>\n",
                     sum.value("scenes", 0), sum.value("scenes_ok", 0), sum.value("scenes_failed", 0),
                     sum.value("ran", 0), sum.value("cached", 0), sum.value("left_out", 0), sum.value("failed", 0),
                     report.value("wall_seconds", 0.0), escape(report.value("cache", "")));
    auto table = [&](const std::vector<json>& rows) {
        std::string t = "<table><tr><th>stage</th><th>for</th><th>status</th><th>seconds</th><th>reason</th></tr>\n";
        for (const auto& st : rows) {
            std::string who = st.value("environment", "");
            if (who.empty() && st.contains("scenes")) who = fmt::format("{} scenes", st["scenes"].size());
            if (who.empty()) who = st.value("scene", "");
            std::string status = st.value("status", "");
            t += fmt::format("<tr><td>{}</td><td>{}</td><td class=\"{}\">{}</td><td>{:.3f}</td><td>{}</td></tr>\n",
                             escape(st.value("stage", "")), escape(who), status, status, st.value("seconds", 0.0),
                             escape(st.value("reason", "")));
        }
        return t + "</table>\n";
    };
    for (const auto& sc : report.value("scenes", json::array())) {
        std::string stem = sc.value("stem", "");
        h += fmt::format("<h2>{} <small class=\"{}\">{}</small></h2>\n", escape(stem),
                         sc.value("status", "") == "ok" ? "cached" : "failed", escape(sc.value("status", "")));
        h += fmt::format("<p>{} &middot; environment: {}</p>\n", escape(sc.value("file", "")),
                         escape(sc.value("environment", "constant ambient")));
        if (sc.contains("error")) h += fmt::format("<p class=\"err\">{}</p>\n", escape(sc["error"].get<std::string>()));
        if (sc.value("status", "") == "ok")
            h += fmt::format("<a href=\"{0}/turntable.usda\"><img src=\"{0}/contact_sheet.png\" alt=\"{0}\"></a>\n",
                             escape(stem));
        h += table(byScene[stem]);
    }
    if (!shared.empty()) {
        h += "<h2>shared stages</h2>\n" + table(shared);
    }
    if (report.contains("not_scenes") && !report["not_scenes"].empty()) {
        h += "<h2>files that are not scenes</h2><ul>\n";
        for (const auto& n : report["not_scenes"])
            h += fmt::format("<li>{}: {}</li>\n", escape(n.value("file", "")), escape(n.value("reason", "")));
        h += "</ul>\n";
    }
    h += "</body></html>\n";
    return h;
}

void writeIndexHtml(const std::filesystem::path& outDir, const json& report) {
    std::filesystem::create_directories(outDir);
    writeFileAtomic(outDir / "index.html", indexHtml(report));
}

}  // namespace heliograph::publish
