#!/usr/bin/env bash
# scripts/plot.py end to end on a real short result: every expected figure written as a valid,
# non-blank PNG; the limits read from the file's resolved YAML; exit 2 on files that are not
# formation-sim results.   Usage: plot_test.sh FORMATION_SIM SOURCE_DIR
set -euo pipefail
exe=$1 src=$2
py=/usr/bin/python3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

"$exe" run "$src/scenarios/paper_turn.yaml" --set duration=20 -o turn.h5 --quiet
"$py" "$src/scripts/plot.py" turn.h5 -o figs >printed.txt
expected="paths relative_x relative_y speed turn_rate formation_error solve_time solve_time_hist
weights_mmpc"
for f in $expected; do
  grep -qx "figs/$f.png" printed.txt || fail "figs/$f.png not printed (printed: $(tr '\n' ' ' <printed.txt))"
done
[[ $(wc -l <printed.txt) -eq 9 ]] || fail "expected 9 paths printed, got $(wc -l <printed.txt)"
[[ $(find figs -type f | wc -l) -eq 9 ]] || fail "expected 9 files in figs/, found: $(ls -a figs)"
# shellcheck disable=SC2046
"$py" "$src/tests/scripts/check_png.py" $(cat printed.txt) || fail "invalid PNG"

# A single-controller file with other limits: no weights figure, and the limits come from the
# file's resolved YAML (not from paper defaults).
"$exe" run "$src/scenarios/paper_turn.yaml" --set duration=10 --set 'limits.speed=[30,50]' \
    --set 'limits.turn_rate=[-0.2,0.15]' --controllers smpc -o smpc.h5 --quiet
"$py" "$src/scripts/plot.py" smpc.h5 -o figs_smpc --dpi 60 >printed_smpc.txt
[[ $(wc -l <printed_smpc.txt) -eq 8 ]] || fail "smpc only: expected 8 figures, got $(cat printed_smpc.txt)"
! grep -q weights printed_smpc.txt || fail "smpc only: a weights figure was written"
"$py" - "$src/scripts/plot.py" smpc.h5 <<'PY' || fail "limits not read from the resolved YAML"
import importlib.util, sys
spec = importlib.util.spec_from_file_location("plot", sys.argv[1])
plot = importlib.util.module_from_spec(spec); spec.loader.exec_module(plot)
s = plot.read_result(sys.argv[2])["settings"]
assert s["speed_limits_mps"] == (30.0, 50.0), s
assert s["turn_rate_limits_radps"] == (-0.2, 0.15), s
assert s["target_m"] == (-50.0, -50.0), s
assert list(plot.read_result(sys.argv[2])["controllers"]) == ["smpc"]
PY

# Not results: exit 2, a message naming the file, nothing written.
expect_input_error() {   # expect_input_error FILE WORDS
  local rc=0
  "$py" "$src/scripts/plot.py" "$1" -o bad_figs >out.txt 2>err.txt || rc=$?
  [[ $rc -eq 2 ]] || fail "$1: exit $rc, expected 2 ($(cat err.txt))"
  grep -q "$1" err.txt || fail "$1: message does not name the file: $(cat err.txt)"
  grep -q "$2" err.txt || fail "$1: message lacks '$2': $(cat err.txt)"
  [[ ! -e bad_figs || -z $(ls -A bad_figs) ]] || fail "$1: figures written for bad input"
}
echo "scenario,controller" >table.csv
expect_input_error table.csv "not an HDF5 file"
"$py" -c "import h5py; h5py.File('other.h5', 'w').attrs['format'] = 'something-else/2'"
expect_input_error other.h5 "not a formation-sim result"
"$py" -c "import h5py; h5py.File('empty.h5', 'w')"
expect_input_error empty.h5 "not a formation-sim result"
expect_input_error missing.h5 "no such file"
# A result file with a dataset removed is refused too, naming the dataset.
"$py" -c "
import h5py, shutil
shutil.copy('smpc.h5', 'cut.h5')
with h5py.File('cut.h5', 'a') as f: del f['smpc/command/speed']"
expect_input_error cut.h5 "command/speed"
echo "plot_test: ok"
