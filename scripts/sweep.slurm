#!/usr/bin/env bash
# A formation-sim sweep as a Slurm job array: each array task runs its slice of the same point
# list as scripts/sweep.sh (the same code: this script only calls it with --slice), then one
# merge builds DIR/sweep.csv, the same table a local run writes. Submit from the repository root
# with an -o folder every node can see:
#
#   sbatch --array=0-3 scripts/sweep.slurm scenarios/paper_turn.yaml \
#       --grid mpc.e_max=1,2,5,10 --grid mpc.horizon=5,10,20 -o sweeps/turn-emax-horizon
#   scripts/sweep.sh --merge sweeps/turn-emax-horizon      # after every task has finished
#
# (or chain the merge: sbatch --dependency=afterok:<jobid> --wrap 'scripts/sweep.sh --merge DIR')
# Task i of n runs the points with index % n == i (round robin), n = SLURM_ARRAY_TASK_COUNT and
# i = SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN, so --array=1-4 works too; SWEEP_TASK_COUNT
# overrides n (for an array with a step, --array=0-30:10, give SWEEP_TASK_COUNT=4 and
# SWEEP_TASK_INDEX). Each task runs its points SLURM_CPUS_PER_TASK at a time (default 1) and
# writes DIR/tasks/task-<i>-of-<n>.csv; a resubmitted array skips the points already complete.
# Without Slurm (tests) set SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT by hand and run it
# with bash.
#SBATCH --job-name=formation-sweep
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output=formation-sweep-%A_%a.out
set -euo pipefail

# Under sbatch this file runs from a copy in Slurm's spool folder: find the repository from the
# submission folder (FORMATION_REPO overrides), else from this file's location.
if [[ -n ${FORMATION_REPO:-} ]]; then
  repo_dir=$FORMATION_REPO
elif [[ -n ${SLURM_SUBMIT_DIR:-} && -x ${SLURM_SUBMIT_DIR}/scripts/sweep.sh ]]; then
  repo_dir=$SLURM_SUBMIT_DIR
else
  repo_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
fi

task_id=${SWEEP_TASK_INDEX:-${SLURM_ARRAY_TASK_ID:?sweep.slurm: SLURM_ARRAY_TASK_ID is not set (submit with sbatch --array=0-N)}}
task_min=${SLURM_ARRAY_TASK_MIN:-0}
[[ -n ${SWEEP_TASK_INDEX:-} ]] && task_min=0
task_count=${SWEEP_TASK_COUNT:-${SLURM_ARRAY_TASK_COUNT:?sweep.slurm: SLURM_ARRAY_TASK_COUNT is not set (set SWEEP_TASK_COUNT)}}
[[ $task_id =~ ^[0-9]+$ && $task_min =~ ^[0-9]+$ && $task_count =~ ^[0-9]+$ ]] ||
  { echo "sweep.slurm: task id '$task_id', min '$task_min', count '$task_count' must be integers" >&2; exit 2; }
index=$((task_id - task_min))

echo "sweep.slurm: task $index of $task_count on $(hostname)" >&2
# --jobs first so that a --jobs among the arguments wins.
exec "$repo_dir/scripts/sweep.sh" --jobs "${SLURM_CPUS_PER_TASK:-1}" "$@" --slice "$index/$task_count"
