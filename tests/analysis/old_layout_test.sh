#!/usr/bin/env bash
# A result file of the layout before descriptions, command/time, command_line, included_* and
# integer counts (tests/analysis/fixtures/old_layout_paper_straight_noise_free.h5, the golden file
# as it was) still works: compare, diff and plot.py read it, and a fresh run of the same case holds every
# one of its values, counts stored as integers equal to its float counts (same_values.py, h5py).
#   Usage: old_layout_test.sh FORMATION_SIM SOURCE_DIR FRESH_DIR
set -uo pipefail
exe=$1 src=$2 fresh=$3
old=$src/tests/analysis/fixtures/old_layout_paper_straight_noise_free.h5
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 2
source "$src/tests/cli_checks.sh"  # passed/failed, ok, bad, expect_exit, expect_grep

expect_exit 0 "compare reads the old file" -- "$exe" compare "$old"
grep -q "iae" out.txt && ok "compare prints the metrics" || bad "compare output: $(cat out.txt)"
expect_exit 0 "diff of the old file with itself" -- "$exe" diff --rtol 0 --atol 0 "$old" "$old"
# The fresh file adds command/time and stores counts as int64: every old value is in it.
if /usr/bin/python3 "$src/tests/analysis/same_values.py" --ignore-root resolved_yaml \
    --ignore-root version "$old" "$fresh/paper_straight_noise_free.h5" >same.txt; then
  ok "every value of the old file is in the fresh one"
else
  bad "old and fresh values: $(cat same.txt)"
fi
grep -q "smpc@qp_failures" same.txt && grep -q "solver/iterations (float64 -> int64)" same.txt &&
  ok "counts changed type only" || bad "retyped list: $(cat same.txt)"
# diff reads old and new alike: an int64 count equals the same float64 count; the one layout
# difference is the added dataset command/time.
"$exe" diff --rtol 0 --atol 0 "$old" "$fresh/paper_straight_noise_free.h5" >diff.txt 2>&1
grep -q "qp_failures\|num_models\|iterations" diff.txt && bad "diff reports a count: $(cat diff.txt)" ||
  ok "diff: no count differs between int64 and float64"
grep -q "command/time" diff.txt && ok "diff: command/time named as added" ||
  bad "diff of old and fresh: $(cat diff.txt)"
# plot.py draws it (one reader for old and new files).
if /usr/bin/python3 "$src/scripts/plot.py" "$old" -o plots >plot.txt 2>&1 &&
   /usr/bin/python3 "$src/tests/scripts/check_png.py" plots/*.png >>plot.txt 2>&1; then
  ok "plot.py draws the old file"
else
  bad "plot.py on the old file: $(cat plot.txt)"
fi
echo "old layout: $passed passed, $failed failed"
((failed == 0))
