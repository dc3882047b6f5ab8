#!/usr/bin/env bash
# scripts/sweep.slurm run locally, one task after another with SLURM_ARRAY_TASK_ID and
# SLURM_ARRAY_TASK_COUNT set by hand (3 tasks for 4 points: uneven slices), then
# `sweep.sh --merge`: the merged table equals the local sweep's, every column but the timing
# ones. Usage: slurm_test.sh FORMATION_SIM SOURCE_DIR
set -euo pipefail
exe=$1 src=$2
py=/usr/bin/python3
scenario=$src/scenarios/paper_turn.yaml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
args=("$scenario" --grid 'mpc.e_max=1,5' --grid 'mpc.horizon=5,10' --set duration=10 --exe "$exe")

"$src/scripts/sweep.sh" "${args[@]}" -o local --jobs 2 2>/dev/null >/dev/null || fail "local sweep failed"
for task in 0 1 2; do
  SLURM_ARRAY_TASK_ID=$task SLURM_ARRAY_TASK_COUNT=3 bash "$src/scripts/sweep.slurm" "${args[@]}" \
      -o array 2>"task$task.log" >/dev/null || fail "task $task failed: $(cat "task$task.log")"
  if ((task < 2)); then   # the merge refuses an unfinished array
    rc=0; "$src/scripts/sweep.sh" --merge array 2>merge.err >/dev/null || rc=$?
    [[ $rc -eq 3 ]] && grep -q "incomplete" merge.err || fail "merge of a partial array: exit $rc"
  fi
done
# Round robin: task i ran the points with index % 3 == i, i.e. 2, 1, 1 points.
for task in 0 1 2; do
  n=$(grep -c '(ran ' "task$task.log" || true)
  want=$(( task == 0 ? 2 : 1 ))
  [[ $n -eq $want ]] || fail "task $task ran $n points, expected $want"
  rows=$(( $(wc -l <"array/tasks/task-$task-of-3.csv") - 1 ))
  [[ $rows -eq $((2 * want)) ]] || fail "task $task CSV has $rows rows"
done
"$src/scripts/sweep.sh" --merge array >/dev/null || fail "merge failed"
"$py" "$src/tests/scripts/compare_csv.py" local/sweep.csv array/sweep.csv || fail "merged table differs from the local sweep"
echo "slurm_test: ok"
