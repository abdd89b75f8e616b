# Sourced by the Slurm tests: wait_jobs ID... polls squeue every 0.2 s until none of the jobs is
# pending or running (sbatch --wait backs off to several seconds between polls).
wait_jobs() {
    local ids
    ids=$(IFS=,; echo "$*")
    while [ -n "$(squeue -h -j "$ids" -o %i 2>/dev/null)" ]; do sleep 0.2; done
}
# job_state ID: the final state of a job (COMPLETED, FAILED, CANCELLED...) from scontrol.
job_state() {
    scontrol -o show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | head -n 1
}
