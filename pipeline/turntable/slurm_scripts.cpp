#include "pipeline/turntable/slurm_scripts.h"

#include "pipeline/core/atomic_file.h"

#include <fmt/format.h>

namespace heliograph::turntable {
namespace fs = std::filesystem;

std::string shellQuote(const std::string& text) {
    const bool plain = !text.empty() && text.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                               "0123456789-_./=,:+@%") == std::string::npos;
    if (plain) return text;
    std::string q = "'";
    for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

namespace {

std::string joined(const std::vector<std::string>& words, const char* sep) {
    std::string s;
    for (const auto& w : words) s += (s.empty() ? "" : sep) + w;
    return s;
}

// The `heliograph run` every job runs: same binary, same directory, same cache, same flags.
std::string runCommand(const SlurmSubmission& s) {
    std::vector<std::string> words = {shellQuote(s.heliograph.string()), "run", shellQuote(s.dir.string()), "--cache",
                                      shellQuote(s.cache.string())};
    for (const auto& a : s.runArgs) words.push_back(shellQuote(a));
    return joined(words, " ");
}

std::string header(const SlurmSubmission& s, const std::string& job, const std::string& what, std::size_t tasks) {
    std::string h = "#!/bin/bash\n";
    h += fmt::format("# Heliograph submission {}: {}.\n", s.folder.filename().string(), what);
    h += "# Written by `heliograph submit --slurm`; sbatch reads the #SBATCH lines below.\n";
    h += fmt::format("#SBATCH --job-name=heliograph-{}\n", job);
    if (tasks > 0) {
        h += fmt::format("#SBATCH --array=0-{}{}\n", tasks - 1, s.arrayMax ? fmt::format("%{}", s.arrayMax) : "");
        h += fmt::format("#SBATCH --output={}/logs/{}-%a.log\n", s.folder.string(), job);
    } else {
        h += fmt::format("#SBATCH --output={}/logs/{}.log\n", s.folder.string(), job);
    }
    if (!s.partition.empty()) h += fmt::format("#SBATCH --partition={}\n", s.partition);
    // One process per task: Heliograph's CPU stages use the task's cores, lavapipe included.
    h += "#SBATCH --ntasks=1\n";
    // A dependency that can never be met (a bake failed) cancels the job instead of leaving it
    // pending; the publish job (afterany) then runs and says which scene tasks did not finish.
    if (job == "scenes") h += "#SBATCH --kill-on-invalid-dep=yes\n";
    h += "set -uo pipefail\n";
    h += "export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp}\n";
    h += fmt::format("sub={}\n", shellQuote(s.folder.string()));
    return h;
}

std::string bakeScript(const SlurmSubmission& s) {
    std::string t = header(s, "bake", "environment bakes, one per array task, each baked once into the shared cache",
                           s.plan.bakes.size());
    t += "# Line SLURM_ARRAY_TASK_ID + 1 of bakes.txt names a scene lit by the environment; --bakes-only\n"
         "# builds that scene's environment bake and BRDF table into the cache and publishes nothing;\n"
         "# --plan-all plans it with every scene of the directory, so the bake is the one they all read.\n";
    t += "scene=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" \"$sub/bakes.txt\")\n";
    t += "i=$SLURM_ARRAY_TASK_ID\n";
    t += "mkdir -p \"$sub/results\"\n";
    t += fmt::format("{} --only \"$scene\" --plan-all --bakes-only --out \"$sub/staging/bake-$i\" --json > \"$sub/results/.bake-$i.json.$$\"\n",
                     runCommand(s));
    t += "status=$?\n";
    t += "mv \"$sub/results/.bake-$i.json.$$\" \"$sub/results/bake-$i.json\"\n";
    t += "# Bad input (a broken HDR) fails only the scenes lit by it: their tasks report it. Anything\n"
         "# else fails the job, and the scene array, which needs every bake (afterok), is cancelled.\n";
    t += "[ $status = 2 ] && { echo \"heliograph: the bake of $scene's environment has bad input (above)\" >&2; exit 0; }\n";
    t += "exit $status\n";
    return t;
}

std::string scenesScript(const SlurmSubmission& s) {
    std::string t = header(s, "scenes", "the scenes whose work is not cached, a few per array task",
                           s.plan.tasks.size());
    t += "# Line SLURM_ARRAY_TASK_ID + 1 of tasks.txt lists the task's scenes (comma-separated), planned\n"
         "# with every scene of the directory (--plan-all: the keys a local run of all of them has). The run\n"
         "# builds their work into the shared cache (a key already there is read, not built again) and\n"
         "# publishes into a staging folder that is removed after: only the publish job writes OUT.\n"
         "# results/task-I.json (the run's report, renamed into place) says the task finished; its exit\n"
         "# status is the run's (2: a scene of the task has bad input; the others still publish).\n";
    t += "i=$SLURM_ARRAY_TASK_ID\n";
    t += "scenes=$(sed -n \"$((i + 1))p\" \"$sub/tasks.txt\")\n";
    t += "mkdir -p \"$sub/results\"\n";
    t += fmt::format("{} --only \"$scenes\" --plan-all --out \"$sub/staging/task-$i\" --json > \"$sub/results/.task-$i.json.$$\"\n",
                     runCommand(s));
    t += "status=$?\n";
    t += "mv \"$sub/results/.task-$i.json.$$\" \"$sub/results/task-$i.json\"\n";
    t += "rm -rf \"$sub/staging/task-$i\"\n";
    t += "exit $status\n";
    return t;
}

std::string publishScript(const SlurmSubmission& s) {
    std::string t = header(s, "publish", "publish every scene from the cache, report.json and index.html", 0);
    t += fmt::format("tasks={}\n", s.plan.tasks.size());
    t += "# A scene task that left no result was killed (scancel, a lost node): its work is not all in\n"
         "# the cache, and this job does not do it in its place. Resubmitting runs only such tasks.\n";
    t += "missing=()\n";
    t += "for ((i = 0; i < tasks; i++)); do\n"
         "    [ -f \"$sub/results/task-$i.json\" ] || missing+=(\"$i: $(sed -n \"$((i + 1))p\" \"$sub/tasks.txt\")\")\n"
         "done\n";
    t += "if ((${#missing[@]})); then\n"
         "    printf 'heliograph: error: scene task %s did not finish; nothing published; submit again\\n' \"${missing[@]}\" >&2\n"
         "    exit 3\n"
         "fi\n";
    t += "# Every scene's work is cached now: this is the local run, and publishes what it would.\n";
    t += fmt::format("{} --out {} --json > \"$sub/.report.json.$$\"\n", runCommand(s), shellQuote(s.out.string()));
    t += "status=$?\n";
    t += "mv \"$sub/.report.json.$$\" \"$sub/report.json\"\n";
    t += "rm -rf \"$sub/staging\"\n";
    t += "exit $status\n";
    return t;
}

std::string lines(const std::vector<std::string>& items) {
    std::string t;
    for (const auto& i : items) t += i + "\n";
    return t;
}

}  // namespace

std::vector<fs::path> writeSlurmScripts(const SlurmSubmission& s) {
    fs::create_directories(s.folder / "logs");
    std::vector<fs::path> scripts;
    auto write = [&](const char* name, const std::string& text) {
        fs::path p = s.folder / name;
        writeFileAtomic(p, text);
        fs::permissions(p, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
        return p;
    };
    if (!s.plan.bakes.empty()) {
        std::vector<std::string> scenes;
        for (const auto& b : s.plan.bakes) scenes.push_back(b.scene);
        writeFileAtomic(s.folder / "bakes.txt", lines(scenes));
        scripts.push_back(write("bake.sbatch", bakeScript(s)));
    }
    if (!s.plan.tasks.empty()) {
        std::vector<std::string> tasks;
        for (const auto& t : s.plan.tasks) tasks.push_back(joined(t, ","));
        writeFileAtomic(s.folder / "tasks.txt", lines(tasks));
        scripts.push_back(write("scenes.sbatch", scenesScript(s)));
    }
    scripts.push_back(write("publish.sbatch", publishScript(s)));
    return scripts;
}

}  // namespace heliograph::turntable
