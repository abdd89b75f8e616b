// Submitting a farm run's scripts (slurm_scripts.h) with sbatch and reading where it stands.
//   submitted: SUB/submission.json records the plan, the scripts and the job ids, so that
//   `heliograph submit --status JOB` finds the submission from any of its job ids in the cache.
// Status comes from the submission's folder (which scene tasks left a result, their scenes' state,
// whether the publish job wrote its report) and from Slurm: squeue for jobs still queued or
// running, sacct where the cluster keeps accounting, else scontrol for jobs Slurm still remembers
// (MinJobAge).
#pragma once

#include "pipeline/turntable/slurm_scripts.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace heliograph::turntable {

// The manifest of a submission (written before anything is submitted, updated with the job ids).
nlohmann::json submissionManifest(const SlurmSubmission& s, const std::vector<std::filesystem::path>& scripts);

// sbatch each script in order, each depending on the one before (scenes afterok on the bakes,
// publish afterany on the scenes), then records the job ids in the manifest (SUB/submission.json).
// Throws std::runtime_error with sbatch's message when it refuses a script (the earlier jobs are
// cancelled with scancel: a submission is whole or absent).
nlohmann::json submitSlurm(const SlurmSubmission& s, const std::vector<std::filesystem::path>& scripts);

// Where the submission holding job `job` stands. InputError when no submission in the cache has it.
nlohmann::json slurmStatus(const std::filesystem::path& cache, const std::string& job);
std::string formatSlurmStatus(const nlohmann::json& status);

// Slurm's MaxArraySize (scontrol show config), 1001 (Slurm's default) when it cannot be read.
std::size_t slurmMaxArraySize();

}  // namespace heliograph::turntable
