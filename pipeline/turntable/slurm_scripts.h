// The sbatch scripts of a farm submission (`heliograph submit --slurm`), written into the
// submission's folder SUB (CACHE/submissions/NAME/) so that every node that mounts the shared
// cache reads them:
//   bake.sbatch     a job array, one task per environment bake not in the cache
//   scenes.sbatch   a job array over the scenes whose work is not cached, K scenes per task
//                   (afterok on the bakes: a scene task then only reads the bakes)
//   publish.sbatch  one job after the scene array ends however it ends (afterany): the same
//                   `heliograph run` as a local run, which now finds every scene's work in the
//                   cache, publishes OUT/<scene>/, report.json and index.html, and reports the
//                   scenes that failed; it refuses to do a task's work itself and names the
//                   tasks that did not finish (killed, node lost): resubmitting runs only those
//   bakes.txt, tasks.txt   line i: the scene(s) of task i (SLURM_ARRAY_TASK_ID = i)
//   results/task-I.json    a finished scene task's report (written by rename: present = finished),
//   results/bake-I.json    and a bake task's
//   logs/                  each task's stderr and stdout (progress lines)
// Every task runs the same binary as the submission, with the same flags, on the shared cache.
#pragma once

#include "pipeline/turntable/farm_plan.h"

#include <filesystem>
#include <string>
#include <vector>

namespace heliograph::turntable {

struct SlurmSubmission {
    std::filesystem::path folder;      // SUB
    std::filesystem::path heliograph;  // the binary, absolute
    std::filesystem::path dir, out, cache;  // absolute
    std::vector<std::string> runArgs;  // the run flags given to submit (frames, size, env...)
    std::string partition;             // empty: the cluster's default
    std::size_t arrayMax = 0;          // 0: no throttle; else at most N array tasks at once
    FarmPlan plan;
};

// Writes the scripts and task lists into s.folder (created). Returns the scripts that have work,
// in submission order (bake.sbatch only when some bake is needed, scenes.sbatch only when some
// scene is). publish.sbatch is always last.
std::vector<std::filesystem::path> writeSlurmScripts(const SlurmSubmission& s);

// 'text' quoted for a POSIX shell.
std::string shellQuote(const std::string& text);

}  // namespace heliograph::turntable
