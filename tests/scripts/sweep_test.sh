#!/usr/bin/env bash
# scripts/sweep.sh on a 2x2 grid: row count and order, swept values, rows equal to a direct
# `formation-sim run` of a point, resume (a rerun reuses every point and rewrites the same
# table; a point with a file missing, and only it, runs again), a grown grid (only the new
# points run), a changed scenario (stale points rerun), failed points counted apart, value
# separators, bad input, and plot_sweep.py on the table (line plot and IAE-ratio heat map).   Usage: sweep_test.sh FORMATION_SIM SOURCE_DIR
set -euo pipefail
exe=$1 src=$2
py=/usr/bin/python3
sweep=$src/scripts/sweep.sh
scenario=$src/scenarios/paper_turn.yaml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
grid=(--grid 'mpc.e_max=1,5' --grid 'mpc.horizon=5,10' --set duration=10 --exe "$exe" -o sw)

"$sweep" "$scenario" "${grid[@]}" --jobs 2 2>log1.txt >/dev/null || fail "sweep failed: $(cat log1.txt)"
[[ $(wc -l <sw/sweep.csv) -eq 9 ]] || fail "expected header + 4 points x 2 controllers, got $(wc -l <sw/sweep.csv) lines"
[[ $(grep -c '(ran ' log1.txt) -eq 4 ]] || fail "expected 4 points run: $(cat log1.txt)"
tail -n 1 log1.txt | grep -qx 'sweep.sh: 4 points: 4 done (0 reused), 0 failed, 0 interrupted' ||
  fail "last line: $(tail -n 1 log1.txt)"
# Point order: the first --grid key slowest, whatever order the jobs finished in.
"$py" - sw/sweep.csv <<'PY' || fail "rows or swept values wrong"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
got = [(r["mpc.e_max"], r["mpc.horizon"], r["controller"], r["duration"]) for r in rows]
want = [(e, h, c, "10") for e in ("1", "5") for h in ("5", "10") for c in ("smpc", "mmpc")]
assert got == want, got
assert all(r["scenario"] == "paper_turn" and r["completed"] == "1" for r in rows)
PY
# The rows of a point are what formation-sim itself writes for that point.
"$exe" run "$scenario" --set duration=10 --set mpc.e_max=5 --set mpc.horizon=10 -o direct.h5 \
    --quiet --summary-csv direct.csv
{ head -n 1 sw/sweep.csv; sed -n '8,9p' sw/sweep.csv; } >point4.csv
"$py" "$src/tests/scripts/compare_csv.py" direct.csv point4.csv || fail "point rows differ from a direct run"

# Rerun: every point reused, files untouched, the same table byte for byte.
cp sw/sweep.csv sweep1.csv
stat -c '%n %y' sw/points/*.h5 sw/points/*.csv >mtimes1.txt
"$sweep" "$scenario" "${grid[@]}" --jobs 2 2>log2.txt >/dev/null || fail "rerun failed: $(cat log2.txt)"
[[ $(grep -c 'reuse .* (complete)' log2.txt) -eq 4 ]] || fail "rerun did not reuse all 4: $(cat log2.txt)"
grep -qx 'sweep.sh: 4 points: 4 done (4 reused), 0 failed, 0 interrupted' log2.txt || fail "rerun count: $(cat log2.txt)"
! grep -q '(ran ' log2.txt || fail "rerun ran a point: $(cat log2.txt)"
stat -c '%n %y' sw/points/*.h5 sw/points/*.csv | cmp -s - mtimes1.txt || fail "rerun touched point files"
cmp -s sw/sweep.csv sweep1.csv || fail "rerun changed sweep.csv"

# Resume: remove point 2's result and point 3's CSV (a point needs both): exactly those rerun.
mapfile -t ids < <("$sweep" "$scenario" "${grid[@]}" --list-points | cut -f1)
[[ ${#ids[@]} -eq 4 ]] || fail "--list-points gave ${#ids[@]} points"
rm sw/points/"${ids[1]}".h5 sw/points/"${ids[2]}".csv
"$sweep" "$scenario" "${grid[@]}" --jobs 2 2>log3.txt >/dev/null || fail "resume failed: $(cat log3.txt)"
[[ $(grep -c '(ran ' log3.txt) -eq 2 ]] || fail "expected 2 points rerun: $(cat log3.txt)"
grep -q "(ran ${ids[1]})" log3.txt && grep -q "(ran ${ids[2]})" log3.txt || fail "wrong points rerun: $(cat log3.txt)"
for i in 0 3; do
  grep "/${ids[i]}\.h5 " mtimes1.txt | cmp -s - <(stat -c '%n %y' "sw/points/${ids[i]}.h5") ||
    fail "point ${ids[i]} was rerun"
done
"$py" "$src/tests/scripts/compare_csv.py" sweep1.csv sw/sweep.csv || fail "resumed table differs"

# A grown grid: values added to a --grid run only the new points, the others are reused, and the
# table holds every point in point order with the reused rows unchanged.
"$sweep" "$scenario" --grid 'mpc.e_max=1,5,8' --grid 'mpc.horizon=5,10' --set duration=10 --exe "$exe" \
    -o sw --jobs 2 2>log4.txt >/dev/null || fail "grown grid failed: $(cat log4.txt)"
[[ $(grep -c '(ran ' log4.txt) -eq 2 && $(grep -c 'reuse .* (complete)' log4.txt) -eq 4 ]] ||
  fail "grown grid: expected 2 run and 4 reused: $(cat log4.txt)"
grep -qx 'sweep.sh: 6 points: 6 done (4 reused), 0 failed, 0 interrupted' log4.txt || fail "grown count: $(cat log4.txt)"
[[ $(wc -l <sw/sweep.csv) -eq 13 ]] || fail "grown table: $(wc -l <sw/sweep.csv) lines"
{ head -n 9 sw/sweep.csv; } | "$py" "$src/tests/scripts/compare_csv.py" sweep1.csv /dev/stdin ||
  fail "grown table: the first 4 points' rows changed"
cp sw/sweep.csv grown.csv   # for plot_sweep.py below (3 x 2 grid)

# A changed scenario (same file, edited): its points no longer match their hash and rerun.
printf 'include: [%s]\nduration: 10\n' "$scenario" >edited.yaml
"$sweep" edited.yaml --grid 'mpc.e_max=1,5' --exe "$exe" -o sw_edit --jobs 2 2>/dev/null >/dev/null ||
  fail "sweep of edited.yaml failed"
printf 'include: [%s]\nduration: 12\n' "$scenario" >edited.yaml
"$sweep" edited.yaml --grid 'mpc.e_max=1,5' --exe "$exe" -o sw_edit --jobs 2 2>log5.txt >/dev/null ||
  fail "rerun of the edited scenario failed: $(cat log5.txt)"
[[ $(grep -c 'rerun .* (its scenario changed since it ran)' log5.txt) -eq 2 ]] ||
  fail "edited scenario: points not rerun: $(cat log5.txt)"
"$py" - sw_edit/points/*.h5 <<'PY' || fail "edited scenario: results are not of duration 12"
import sys, h5py
for p in sys.argv[1:]:
    assert "duration: 12" in h5py.File(p, "r").attrs["resolved_yaml"], p
PY

# Failed points counted apart from done ones: a horizon formation-sim rejects fails its points
# alone (exit 2), the others finish.
rc=0; "$sweep" "$scenario" --grid 'mpc.e_max=1,5' --grid 'mpc.horizon=5,-1' --set duration=5 \
    --exe "$exe" -o sw_fail --jobs 2 2>log6.txt >/dev/null || rc=$?
[[ $rc -eq 2 ]] || fail "failed points: exit $rc, expected 2: $(cat log6.txt)"
grep -qx 'sweep.sh: 4 points: 2 done (0 reused), 2 failed, 0 interrupted' log6.txt ||
  fail "failed points count: $(cat log6.txt)"

# Values containing commas: ';' as the separator, or commas outside brackets; both the same.
"$sweep" "$scenario" --grid 'limits.speed=[30,50];[35,45]' --list-points | cut -f2 >sep1.txt
"$sweep" "$scenario" --grid 'limits.speed=[30,50],[35,45]' --list-points | cut -f2 >sep2.txt
printf 'limits.speed=[30,50]\nlimits.speed=[35,45]\n' | cmp -s - sep1.txt || fail "';' split: $(cat sep1.txt)"
cmp -s sep1.txt sep2.txt || fail "bracket-aware ',' split differs: $(cat sep2.txt)"
"$sweep" "$scenario" --grid 'limits.speed=[30,50];[35,45]' --set duration=10 --set controllers=[smpc] \
    --exe "$exe" -o sw_lists --jobs 2 2>/dev/null >/dev/null || fail "list-valued sweep failed"
"$py" - sw_lists/sweep.csv <<'PY' || fail "list values wrong in the table"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
assert [r["limits.speed"] for r in rows] == ["[30,50]", "[35,45]"], rows
PY

# A misspelt key: exit 2 before anything runs, with formation-sim's message.
rc=0; "$sweep" "$scenario" --grid mpc.horizn=5,10 --exe "$exe" -o sw_bad 2>err.txt || rc=$?
[[ $rc -eq 2 ]] || fail "misspelt key: exit $rc, expected 2"
grep -q "horizn" err.txt || fail "misspelt key: message lacks the key: $(cat err.txt)"
[[ -z $(ls -A sw_bad/points) ]] || fail "misspelt key: something ran"
# Another sweep (other --grid keys, another --set) into the same folder is refused.
rc=0; "$sweep" "$scenario" --grid mpc.e_max=2 --exe "$exe" -o sw 2>err.txt || rc=$?
[[ $rc -eq 2 ]] && grep -q "different sweep" err.txt || fail "foreign sweep folder accepted: $rc $(cat err.txt)"
rc=0; "$sweep" "$scenario" --grid 'mpc.e_max=1,5' --grid 'mpc.horizon=5,10' --set duration=20 \
    --exe "$exe" -o sw 2>err.txt || rc=$?
[[ $rc -eq 2 ]] && grep -q "different sweep" err.txt || fail "other --set accepted: $rc $(cat err.txt)"

# plot_sweep.py: a PNG from the table; a key that was not swept is an input error.
"$py" "$src/scripts/plot_sweep.py" sw/sweep.csv --x mpc.e_max -o plot.png >/dev/null
"$py" "$src/tests/scripts/check_png.py" plot.png || fail "plot_sweep PNG invalid"
rc=0; "$py" "$src/scripts/plot_sweep.py" sw/sweep.csv --x mpc.xi -o bad.png 2>err.txt || rc=$?
[[ $rc -eq 2 && ! -e bad.png ]] || fail "plot_sweep bad --x: exit $rc"
# The heat map of mmpc / smpc IAE over the 3 x 2 grid (the default for a table with two swept
# keys), its ratios recomputed here from the CSV, and the axis units from `formation-sim schema`.
"$py" "$src/scripts/plot_sweep.py" grown.csv --exe "$exe" -o map.png >/dev/null 2>err.txt ||
  fail "plot_sweep map: $(cat err.txt)"
"$py" "$src/tests/scripts/check_png.py" map.png || fail "plot_sweep map PNG invalid"
! grep -q "note:" err.txt || fail "plot_sweep map: no units: $(cat err.txt)"
"$py" - "$src/scripts" "$exe" grown.csv <<'PY' || fail "plot_sweep ratios or units wrong"
import csv, math, sys
sys.path.insert(0, sys.argv[1])
import plot_sweep as ps
rows = list(csv.DictReader(open(sys.argv[3], newline="")))
xs, ys, grid = ps.ratio_grid(rows, "mpc.e_max", "mpc.horizon", "iae_m_s")
assert xs == ["1", "5", "8"] and ys == ["5", "10"], (xs, ys)
iae = {(r["mpc.e_max"], r["mpc.horizon"], r["controller"]): float(r["iae_m_s"]) for r in rows}
for j, y in enumerate(ys):
    for i, x in enumerate(xs):
        assert grid[j][i] == iae[(x, y, "mmpc")] / iae[(x, y, "smpc")], (x, y)
units = ps.schema_units(sys.argv[2])
assert ps.label("mpc.e_max", ps.key_units("mpc.e_max", units)) == "mpc.e_max (m)"
assert ps.key_units("leader.path[1].turn_rate", units) == "rad/s"
assert ps.label("iae_m_s", ps.metric_units("iae_m_s")) == "iae_m_s (m·s)"
assert ps.metric_units("solve_time_p99_us") == "µs" and ps.metric_units("qp_failures") == ""
# A missing point is NaN (grey), not a crash.
rows = [r for r in rows if not (r["mpc.e_max"] == "8" and r["controller"] == "smpc")]
assert math.isnan(ps.ratio_grid(rows, "mpc.e_max", "mpc.horizon", "iae_m_s")[2][0][2])
PY
# One swept key is no map; a third swept key is refused.
rc=0; "$py" "$src/scripts/plot_sweep.py" sw_lists/sweep.csv --exe "$exe" -o bad.png 2>err.txt || rc=$?
[[ $rc -eq 2 && ! -e bad.png ]] && grep -q "two swept keys" err.txt || fail "map of a 1-D table: exit $rc $(cat err.txt)"
echo "sweep_test: ok"
