#!/usr/bin/env bash
# scripts/sweep.sh on a 2x2 grid: row count and order, swept values, rows equal to a direct
# `formation-sim run` of a point, resume (a rerun skips every point and rewrites the same
# table; a point with a file missing, and only it, runs again), value separators, bad input,
# and plot_sweep.py on the table.   Usage: sweep_test.sh FORMATION_SIM SOURCE_DIR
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

# Rerun: every point skipped, files untouched, the same table byte for byte.
cp sw/sweep.csv sweep1.csv
stat -c '%n %y' sw/points/*.h5 sw/points/*.csv >mtimes1.txt
"$sweep" "$scenario" "${grid[@]}" --jobs 2 2>log2.txt >/dev/null || fail "rerun failed: $(cat log2.txt)"
[[ $(grep -c 'skip .* (complete)' log2.txt) -eq 4 ]] || fail "rerun did not skip all 4: $(cat log2.txt)"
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
# Another sweep into the same folder is refused.
rc=0; "$sweep" "$scenario" --grid mpc.e_max=2 --exe "$exe" -o sw 2>err.txt || rc=$?
[[ $rc -eq 2 ]] && grep -q "different sweep" err.txt || fail "foreign sweep folder accepted: $rc $(cat err.txt)"

# plot_sweep.py: a PNG from the table; a key that was not swept is an input error.
"$py" "$src/scripts/plot_sweep.py" sw/sweep.csv --x mpc.e_max -o plot.png >/dev/null
"$py" "$src/tests/scripts/check_png.py" plot.png || fail "plot_sweep PNG invalid"
rc=0; "$py" "$src/scripts/plot_sweep.py" sw/sweep.csv --x mpc.xi -o bad.png 2>err.txt || rc=$?
[[ $rc -eq 2 && ! -e bad.png ]] || fail "plot_sweep bad --x: exit $rc"
echo "sweep_test: ok"
