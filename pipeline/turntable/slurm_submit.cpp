#include "pipeline/turntable/slurm_submit.h"

#include "pipeline/core/atomic_file.h"
#include "pipeline/core/error.h"
#include "pipeline/core/version.h"

#include <fmt/format.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <map>
#include <regex>
#include <sys/wait.h>

namespace heliograph::turntable {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct ToolResult {
    int status = -1;  // the exit status; -1 when it could not be run
    std::string output;  // stdout and stderr
};

ToolResult runTool(const std::vector<std::string>& argv) {
    std::string cmd;
    for (const auto& a : argv) cmd += (cmd.empty() ? "" : " ") + shellQuote(a);
    cmd += " 2>&1";
    ToolResult r;
    std::FILE* p = popen(cmd.c_str(), "r");
    if (!p) return r;
    std::array<char, 4096> buf;
    std::size_t n;
    while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
    int w = pclose(p);
    r.status = WIFEXITED(w) ? WEXITSTATUS(w) : -1;
    return r;
}

std::string firstLine(const std::string& text) {
    std::string l = text.substr(0, text.find('\n'));
    return l.empty() ? "(no output)" : l;
}

json readJson(const fs::path& p) {
    std::ifstream in(p);
    if (!in) return nullptr;
    json j = json::parse(in, nullptr, false);
    return j.is_discarded() ? json(nullptr) : j;
}

std::string now() {
    std::time_t t = std::time(nullptr);
    std::array<char, 32> b;
    std::strftime(b.data(), b.size(), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
    return b.data();
}

}  // namespace

json submissionManifest(const SlurmSubmission& s, const std::vector<fs::path>& scripts) {
    json bakes = json::array();
    for (const auto& b : s.plan.bakes)
        bakes.push_back({{"key", b.key}, {"environment", b.environment}, {"scene", b.scene}, {"scenes", b.scenes}});
    json names = json::array();
    for (const auto& p : scripts) names.push_back(p.filename().string());
    return {{"heliograph", kVersion},     {"submitted", now()},
            {"scheduler", "slurm"},       {"dir", s.dir.string()},
            {"out", s.out.string()},      {"cache", s.cache.string()},
            {"binary", s.heliograph.string()}, {"run_args", s.runArgs},
            {"partition", s.partition},   {"array_max", s.arrayMax},
            {"scenes", s.plan.scenes},    {"bakes", bakes},
            {"tasks", s.plan.tasks},      {"cached", s.plan.cached},
            {"failing", s.plan.failing},  {"scripts", names},
            {"jobs", json::object()}};
}

json submitSlurm(const SlurmSubmission& s, const std::vector<fs::path>& scripts) {
    json manifest = submissionManifest(s, scripts);
    std::vector<std::string> submitted;
    std::string previous, previousName;
    for (const auto& script : scripts) {
        const std::string name = script.stem().string();  // bake, scenes, publish
        std::vector<std::string> argv = {"sbatch", "--parsable"};
        if (!previous.empty())
            argv.push_back(fmt::format("--dependency={}:{}", name == "publish" ? "afterany" : "afterok", previous));
        argv.push_back(script.string());
        ToolResult r = runTool(argv);
        static const std::regex id(R"(^(\d+)(;\S+)?\s*$)");
        std::smatch m;
        std::string out = r.output;
        while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
        std::string last = out.substr(out.rfind('\n') == std::string::npos ? 0 : out.rfind('\n') + 1);
        if (r.status != 0 || !std::regex_match(last, m, id)) {
            if (!submitted.empty()) {
                std::vector<std::string> cancel = {"scancel"};
                cancel.insert(cancel.end(), submitted.begin(), submitted.end());
                runTool(cancel);
            }
            throw std::runtime_error(fmt::format("sbatch {}: {}", script.string(),
                                                 r.status < 0 ? "could not be run" : firstLine(r.output)));
        }
        previous = m[1];
        previousName = name;
        submitted.push_back(previous);
        manifest["jobs"][name] = previous;
    }
    writeFileAtomic(s.folder / "submission.json", manifest.dump(2) + "\n");
    return manifest;
}

std::size_t slurmMaxArraySize() {
    ToolResult r = runTool({"scontrol", "show", "config"});
    static const std::regex re(R"(MaxArraySize\s*=\s*(\d+))");
    std::smatch m;
    if (r.status == 0 && std::regex_search(r.output, m, re)) return std::stoul(m[1]);
    return 1001;
}

namespace {

// State of each job id (arrays: of each task, "ID_I"), from squeue, then sacct, then scontrol.
std::map<std::string, std::string> jobStates(const std::vector<std::string>& ids) {
    std::map<std::string, std::string> states;
    std::string list;
    for (const auto& i : ids) list += (list.empty() ? "" : ",") + i;
    ToolResult q = runTool({"squeue", "-h", "-r", "-j", list, "-o", "%i %T"});
    std::istringstream qs(q.status == 0 ? q.output : "");
    for (std::string id, st; qs >> id >> st;) states[id] = st;
    ToolResult a = runTool({"sacct", "-n", "-X", "-P", "-j", list, "-o", "JobID,State"});
    if (a.status == 0) {
        std::istringstream as(a.output);
        for (std::string line; std::getline(as, line);) {
            auto bar = line.find('|');
            if (bar == std::string::npos) continue;
            std::string id = line.substr(0, bar), st = line.substr(bar + 1);
            st = st.substr(0, st.find(' '));
            states.emplace(id, st);
        }
    }
    for (const auto& i : ids) {
        ToolResult c = runTool({"scontrol", "-o", "show", "job", i});
        if (c.status != 0) continue;
        static const std::regex task(R"(JobId=\d+ ArrayJobId=(\d+) ArrayTaskId=(\S+) .*?JobState=(\S+))");
        static const std::regex plain(R"(JobId=(\d+) .*?JobState=(\S+))");
        std::istringstream cs(c.output);
        for (std::string line; std::getline(cs, line);) {
            std::smatch m;
            if (std::regex_search(line, m, task)) states.emplace(m[1].str() + "_" + m[2].str(), m[3]);
            else if (std::regex_search(line, m, plain)) states.emplace(m[1], m[2]);
        }
    }
    return states;
}

}  // namespace

json slurmStatus(const fs::path& cache, const std::string& job) {
    fs::path folder;
    json manifest;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(cache / "submissions", ec)) {
        json m = readJson(e.path() / "submission.json");
        if (!m.is_object()) continue;
        for (const auto& [name, id] : m["jobs"].items())
            if (id == job) folder = e.path(), manifest = m;
    }
    if (folder.empty()) throw InputError(job, "no submission in " + (cache / "submissions").string() + " has this job");
    std::vector<std::string> ids;
    for (const auto& [name, id] : manifest["jobs"].items()) ids.push_back(id);
    auto states = jobStates(ids);
    json jobs = json::object();
    for (const auto& [name, id] : manifest["jobs"].items()) {
        json j = {{"id", id}};
        std::map<std::string, int> count;
        for (const auto& [sid, st] : states)
            if (sid == id.get<std::string>() || sid.rfind(id.get<std::string>() + "_", 0) == 0) ++count[st];
        j["states"] = count;
        jobs[name] = j;
    }
    const json& tasks = manifest["tasks"];
    json scenes = json::object();
    std::size_t finished = 0;
    for (std::size_t i = 0; i < tasks.size(); ++i) {
        json r = readJson(folder / "results" / fmt::format("task-{}.json", i));
        if (!r.is_object()) {
            for (const auto& s : tasks[i]) scenes[s.get<std::string>()] = "not finished";
            continue;
        }
        ++finished;
        for (const auto& s : r["scenes"]) scenes[s["stem"].get<std::string>()] = s.value("status", "?");
    }
    json status = {{"submission", folder.string()}, {"jobs", jobs}, {"tasks", tasks.size()},
                   {"tasks_finished", finished}, {"scenes", scenes}};
    json report = readJson(folder / "report.json");
    if (report.is_object()) status["published"] = report["summary"];
    return status;
}

std::string formatSlurmStatus(const json& s) {
    std::string t = fmt::format("submission {}\n", s["submission"].get<std::string>());
    for (const auto& [name, j] : s["jobs"].items()) {
        std::string states;
        for (const auto& [st, n] : j["states"].items()) states += fmt::format(" {} {}", n.get<int>(), st);
        t += fmt::format("  {:8} job {}:{}\n", name, j["id"].get<std::string>(), states.empty() ? " (Slurm no longer knows it)" : states);
    }
    t += fmt::format("  scene tasks finished: {} of {}\n", s["tasks_finished"].get<std::size_t>(), s["tasks"].get<std::size_t>());
    for (const auto& [scene, st] : s["scenes"].items()) t += fmt::format("    {}: {}\n", scene, st.get<std::string>());
    if (s.contains("published"))
        t += fmt::format("  published: {} of {} scenes ok, {} failed\n", s["published"]["scenes_ok"].get<int>(),
                         s["published"]["scenes"].get<int>(), s["published"]["scenes_failed"].get<int>());
    else
        t += "  not published yet\n";
    return t;
}

}  // namespace heliograph::turntable
