#!/usr/bin/env bash
# The cluster runs batch jobs: a job's output file holds what it printed on the node, its state is
# COMPLETED; a job that exits 3 ends FAILED with exit code 3.
#   smoke_test.sh CLUSTER_DIR
set -eu
here=$(dirname "$0")
"$here/cluster.sh" check "$1" || exit $?
eval "$("$here/cluster.sh" env "$1")"
. "$here/jobs.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ok=$(sbatch --parsable -o "$tmp/ok.out" --wrap 'echo "task $SLURM_JOB_ID on $SLURMD_NODENAME"')
bad=$(sbatch --parsable -o /dev/null --wrap 'exit 3')
wait_jobs "$ok" "$bad"
grep -q "^task $ok on heliograph-node$" "$tmp/ok.out" || { echo "unexpected output: $(cat "$tmp/ok.out")"; exit 1; }
[ "$(job_state "$ok")" = COMPLETED ] || { echo "job $ok: $(job_state "$ok")"; exit 1; }
[ "$(job_state "$bad")" = FAILED ] || { echo "failing job $bad: $(job_state "$bad")"; exit 1; }
scontrol -o show job "$bad" | grep -q 'ExitCode=3:0' || { echo "failing job $bad lost its exit code"; exit 1; }
echo ok
