#!/usr/bin/env bash
# The figures behind the run size limits (src/sim/run_budget.hpp, docs/testing.md): peak RSS
# and result size of formation-sim runs against the estimate, for one SMPC follower at two
# durations (the per-sample slope) and for formations of 25, 50 and 100 followers (the n^2
# growth of the pairwise separations; 100 is the limit).
#   scripts/bench_limits.sh [FORMATION_SIM]   (default build/apps/formation-sim/formation-sim)
set -euo pipefail
exe=$(realpath "${1:-build/apps/formation-sim/formation-sim}")
work=$(mktemp -d "${TMPDIR:-/tmp}/formation_limits.XXXXXX")
trap 'rm -rf -- "$work"' EXIT
cd "$work"
scenario() {   # scenario FOLLOWERS DURATION CONTROLLER
  echo "name: n$1"; echo "duration: $2"; echo "dt: 0.2"; echo "leader: {speed: 40}"
  echo "controllers: [$3]"; echo "followers:"
  for ((i = 0; i < $1; i++)); do
    echo "  - {name: f$i, relative: [$((-100 - 10 * i)), $((40 + 5 * i))], target: [$((-40 - 10 * i)), $((30 + 5 * i))]}"
  done
}
measure() {    # measure LABEL FOLLOWERS DURATION CONTROLLER
  scenario "$2" "$3" "$4" >s.yaml
  /usr/bin/time -f "%M" -o rss.txt "$exe" run s.yaml -o r.h5 --quiet
  printf '%-28s rss %8d KiB  file %10d B\n' "$1" "$(cat rss.txt)" "$(stat -c %s r.h5)"
}
echo "one follower, per-sample slope (samples = duration / 0.2 + 1):"
measure "smpc, 20000 s (100001 samples)" 1 20000 smpc
measure "smpc, 80000 s (400001 samples)" 1 80000 smpc
measure "mmpc, 20000 s (100001 samples)" 1 20000 mmpc
echo "formations, 5 steps (separations: n(n-1)/2 datasets per controller):"
for n in 25 50 100; do measure "smpc, $n followers" "$n" 1 smpc; done
