#!/usr/bin/env bash
# Sizes and write times of result files at compression level 0 and the default
# (docs/performance.md, "The result file"): paper_turn as it is, paper_turn flown for an hour,
# and a 50-follower formation flown for an hour (generated here: a leader flying straight and 50
# followers forming a 5 x 10 grid behind it, SMPC only). The write time is the `write` phase of
# formation-phases (building the file with HDF5, writing it, fsync and rename): the median of
# REPEATS passes after the first, in the folder OUT_DIR (default: a temporary folder under /tmp).
#
#   scripts/result_sizes.sh [REPEATS] [OUT_DIR]     # LEVELS="0 1 4" to choose the levels
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${FORMATION_BUILD_DIR:-$root/build}"
case "$build" in /*) ;; *) build="$root/$build" ;; esac
repeats="${1:-3}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >&2
fi
cmake --build "$build" -j2 --target formation-phases >&2
phases="$build/apps/formation-bench/formation-phases"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/formation-sizes.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
out_dir="${2:-$tmp}"
mkdir -p "$out_dir"

cat >"$tmp/paper_turn_hour.yaml" <<YAML
include: ["$root/scenarios/paper_turn.yaml"]
name: paper_turn_hour
duration: 3600
YAML
/usr/bin/python3 - "$tmp/fifty_hour.yaml" "$root/configs/paper.yaml" <<'PY'
import sys
import yaml
followers = []
for row in range(5):
    for col in range(10):
        i = row * 10 + col + 1
        x, y = -60.0 - 40.0 * row, (col - 4.5) * 40.0
        followers.append({"name": f"f{i}", "relative": [x - 50.0, y * 1.2], "target": [x, y]})
scenario = {"include": [sys.argv[2]], "name": "fifty_followers_hour",
            "duration": 3600, "leader": {"position": [0, 0], "heading": 0},
            "followers": followers, "controllers": ["smpc"]}
with open(sys.argv[1], "w") as f:
    yaml.safe_dump(scenario, f, sort_keys=False)
PY

echo "| scenario | level | file size (bytes) | write, median ms |"
echo "|---|---|---|---|"
for scenario in "$root/scenarios/paper_turn.yaml" "$tmp/paper_turn_hour.yaml" "$tmp/fifty_hour.yaml"; do
  name=$(basename "$scenario" .yaml)
  for level in ${LEVELS:-0 4}; do
    out="$out_dir/$name-$level.h5"
    write_ms=$("$phases" "$scenario" "$out" "$repeats" "$level" |
               awk '$1 == "write" { printf "%.1f", $3 / 1000 }')
    echo "| $name | $level | $(stat -c %s "$out") | $write_ms |"
  done
done
