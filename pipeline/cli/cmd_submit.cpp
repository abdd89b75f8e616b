// heliograph submit DIR --slurm --out OUT --cache SHARED: the run of an asset directory as a
// Slurm job array over a shared artifact cache. Plans locally with run's planner (and run's
// flags, which every task gets too), writes documented sbatch scripts into
// SHARED/submissions/NAME/ (pipeline/turntable/slurm_scripts.h) and submits them with sbatch,
// unless --dry-run. heliograph submit --status JOB: where the submission holding JOB stands.
#include "pipeline/cli/commands.h"
#include "pipeline/core/atomic_file.h"
#include "pipeline/core/error.h"
#include "pipeline/turntable/farm_plan.h"
#include "pipeline/turntable/slurm_submit.h"
#include "pipeline/turntable/turntable_run.h"

#include <fmt/format.h>
#include <unistd.h>

#include <ctime>
#include <iostream>
#include <set>

namespace heliograph::cli {

namespace {
namespace fs = std::filesystem;

struct SubmitArgs {
    bool slurm = false, dryRun = false;
    std::string partition, status;
    std::size_t arrayMax = 0, chunk = 1;
    std::vector<CLI::Option*> runOptions;  // run's flags, forwarded to every task
    CLI::Option *out = nullptr, *cache = nullptr;
};

// The run flags the user gave, as `heliograph run` takes them (paths made absolute: tasks run
// elsewhere). dir, --out, --cache and --json are the submission's own.
std::vector<std::string> forwardedRunArgs(const SubmitArgs& s) {
    static const std::set<std::string> own = {"dir", "out", "cache", "json", "plan-all"};
    std::vector<std::string> args;
    for (CLI::Option* o : s.runOptions) {
        if (!o->count() || o->get_lnames().empty() || own.count(o->get_lnames().front())) continue;
        const std::string flag = "--" + o->get_lnames().front();
        if (o->get_type_size() == 0) {
            args.push_back(flag);
            continue;
        }
        for (const auto& r : o->results()) {
            args.push_back(flag);
            args.push_back(flag == "--env" || flag == "--asset-root" ? fs::absolute(r).lexically_normal().string() : r);
        }
    }
    return args;
}

std::string submissionName() {
    std::time_t t = std::time(nullptr);
    char b[32];
    std::strftime(b, sizeof b, "%Y%m%d-%H%M%S", std::gmtime(&t));
    return fmt::format("{}-{}", b, getpid());
}

bool onPath(const std::string& tool) {
    const char* path = std::getenv("PATH");
    std::string p = path ? path : "";
    for (std::size_t a = 0, b; a <= p.size(); a = b + 1) {
        b = p.find(':', a);
        if (b == std::string::npos) b = p.size();
        std::error_code ec;
        if (b > a && fs::is_regular_file(fs::path(p.substr(a, b - a)) / tool, ec)) return true;
    }
    return false;
}

// Every usage mistake, in one place: exit 2 with one line.
void validate(const SubmitArgs& s) {
    if (!s.cache->count()) throw InputError("submit", "--cache SHARED is required (a folder every node shares)");
    if (!s.status.empty()) return;
    if (!s.slurm) throw InputError("submit", "name the scheduler: --slurm (the only one so far)");
    if (!s.out->count()) throw InputError("submit", "--out OUT is required (a folder every node can write)");
    for (CLI::Option* o : s.runOptions)
        if (o->count() && o->check_lname("bakes-only"))
            throw InputError("submit", "--bakes-only is what the bake job runs, not a submit option");
    if (!s.dryRun && !onPath("sbatch"))
        throw InputError("submit", "sbatch is not on PATH (install slurm-client, or use --dry-run)");
}

int submit(const SubmitArgs& s, const TurntableArgs& a) {
    engine::Progress progress(stderr);
    progress.quiet = true;
    turntable::TurntableOptions o = turntableOptions(a, true, &progress);
    auto planned = turntable::runTurntables(o);
    turntable::SlurmSubmission sub;
    sub.dir = fs::absolute(o.dir).lexically_normal();
    sub.out = fs::absolute(o.out).lexically_normal();
    sub.cache = fs::absolute(o.cache).lexically_normal();
    sub.folder = sub.cache / "submissions" / submissionName();
    sub.heliograph = fs::read_symlink("/proc/self/exe");
    sub.runArgs = forwardedRunArgs(s);
    sub.partition = s.partition;
    sub.arrayMax = s.arrayMax;
    sub.plan = turntable::farmPlan(planned.report, s.chunk);
    const std::size_t arrays = std::max(sub.plan.tasks.size(), sub.plan.bakes.size());
    if (!s.dryRun && arrays > 0 && arrays > turntable::slurmMaxArraySize() - 1)
        throw InputError("--chunk", fmt::format("{} tasks exceed the cluster's MaxArraySize ({}): raise --chunk",
                                                arrays, turntable::slurmMaxArraySize()));
    auto scripts = turntable::writeSlurmScripts(sub);
    nlohmann::json manifest = s.dryRun ? turntable::submissionManifest(sub, scripts) : turntable::submitSlurm(sub, scripts);
    if (s.dryRun) writeFileAtomic(sub.folder / "submission.json", manifest.dump(2) + "\n");
    if (turntableJson(a)) {
        std::cout << manifest.dump(2) << "\n";
        return 0;
    }
    std::cout << fmt::format("{} {}: {} scenes: {} to render in {} task(s) of up to {}, {} cached, {} failing at import; "
                             "{} environment bake(s)\n",
                             s.dryRun ? "wrote" : "submitted", sub.folder.string(), sub.plan.scenes,
                             sub.plan.scenes - sub.plan.cached.size() - sub.plan.failing.size(), sub.plan.tasks.size(),
                             s.chunk, sub.plan.cached.size(), sub.plan.failing.size(), sub.plan.bakes.size());
    for (const auto& [name, id] : manifest["jobs"].items())
        std::cout << fmt::format("  {} job {}\n", name, id.get<std::string>());
    if (!s.dryRun)
        std::cout << fmt::format("  heliograph submit --status {} --cache {}\n",
                                 manifest["jobs"]["publish"].get<std::string>(), sub.cache.string());
    return 0;
}

}  // namespace

Command registerSubmit(CLI::App& app) {
    auto* cmd = app.add_subcommand("submit", "run an asset directory on a Slurm cluster: a job array over a shared cache");
    cmd->footer("Every task runs `heliograph run` with the same flags on the shared cache; the publish job writes OUT.\n"
                "Exit status: 0 submitted (or written, --dry-run); 2 a usage mistake or bad input; 1 sbatch refused.");
    auto a = makeTurntableArgs();
    auto s = std::make_shared<SubmitArgs>();
    const std::size_t before = cmd->get_options().size();
    addTurntableOptions(*cmd, *a);
    auto all = cmd->get_options();
    s->runOptions.assign(all.begin() + before, all.end());
    for (CLI::Option* o : s->runOptions) {
        if (o->check_lname("out")) s->out = o;
        if (o->check_lname("cache")) s->cache = o;
    }
    cmd->add_flag("--slurm", s->slurm, "submit to Slurm with sbatch (the scheduler; required)");
    cmd->add_option("--partition", s->partition, "Slurm partition for every job (default: the cluster's default)");
    cmd->add_option("--array-max", s->arrayMax, "at most N array tasks running at once (sbatch --array=...%N)")
        ->check(CLI::Range(std::size_t(1), std::size_t(1000000)));
    cmd->add_option("--chunk", s->chunk, "scenes per array task (default 1)")->check(CLI::Range(std::size_t(1), std::size_t(100000)));
    cmd->add_flag("--dry-run", s->dryRun, "write the scripts into SHARED/submissions/NAME/ and submit nothing");
    cmd->add_option("--status", s->status, "where the submission holding Slurm job JOB stands (reads --cache)");
    return [a, s]() {
        validate(*s);
        if (!s->status.empty()) {
            auto st = turntable::slurmStatus(turntableOptions(*a, true, nullptr).cache, s->status);
            if (turntableJson(*a)) std::cout << st.dump(2) << "\n";
            else std::cout << turntable::formatSlurmStatus(st);
            return 0;
        }
        return submit(*s, *a);
    };
}

}  // namespace heliograph::cli
