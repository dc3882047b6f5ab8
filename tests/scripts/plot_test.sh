#!/usr/bin/env bash
# scripts/plot.py end to end on a real short result: every expected figure written as a valid,
# non-blank PNG; the limits read from the file's resolved YAML; all four controllers; a
# synthetic `followers:` file built with h5py; exit 2 on files that are not
# formation-sim results (several files, options: plot_overlay_test.sh).
# Usage: plot_test.sh FORMATION_SIM SOURCE_DIR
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

# All four controllers: the same nine figures, weights for MMPC only (SMPC, AMPC and NMPC have
# no model_set), and a colour of its own for each controller.
"$exe" run "$src/scenarios/paper_turn.yaml" --set duration=10 --controllers smpc,mmpc,ampc,nmpc \
    -o four.h5 --quiet
"$py" "$src/scripts/plot.py" four.h5 -o figs_four --dpi 60 >printed_four.txt
[[ $(wc -l <printed_four.txt) -eq 9 ]] || fail "four controllers: expected 9 figures, got $(cat printed_four.txt)"
grep -qx "figs_four/weights_mmpc.png" printed_four.txt || fail "four controllers: no weights_mmpc.png"
[[ $(grep -c weights printed_four.txt) -eq 1 ]] || fail "four controllers: weights for more than MMPC"
# shellcheck disable=SC2046
"$py" "$src/tests/scripts/check_png.py" $(cat printed_four.txt) || fail "four controllers: invalid PNG"
"$py" - "$src/scripts/plot.py" four.h5 <<'PY' || fail "four controllers: order or colours"
import importlib.util, sys
spec = importlib.util.spec_from_file_location("plot", sys.argv[1])
plot = importlib.util.module_from_spec(spec); spec.loader.exec_module(plot)
ctrls = plot.read_result(sys.argv[2])["controllers"]
assert list(ctrls) == ["smpc", "mmpc", "ampc", "nmpc"], list(ctrls)
colours = [plot.colour_of(c, i) for i, c in enumerate(ctrls)]
assert len(set(colours)) == 4, colours
assert "weights" not in ctrls["ampc"] and "weights" not in ctrls["nmpc"]
PY

# A `followers:` file, written with h5py by followers_fixture.py from turn.h5: formation
# groups /smpc, /mmpc with separation/*, followers f1 (retargeted: target/{x,y}) and wing_2 (its
# own speed limits) nested in them.
"$py" "$src/tests/scripts/followers_fixture.py" turn.h5 formation.h5
"$py" "$src/scripts/plot.py" formation.h5 -o figs_formation --dpi 60 >printed_formation.txt
expected="paths separation relative_x_f1 relative_y_f1 speed_f1 turn_rate_f1 formation_error_f1
relative_x_wing_2 relative_y_wing_2 speed_wing_2 turn_rate_wing_2 formation_error_wing_2
solve_time solve_time_hist weights_mmpc_f1 weights_mmpc_wing_2"
for f in $expected; do
  grep -qx "figs_formation/$f.png" printed_formation.txt ||
    fail "followers: figs_formation/$f.png not printed (printed: $(tr '\n' ' ' <printed_formation.txt))"
done
[[ $(wc -l <printed_formation.txt) -eq 16 ]] || fail "followers: expected 16 paths printed, got $(wc -l <printed_formation.txt)"
[[ $(find figs_formation -type f | wc -l) -eq 16 ]] || fail "followers: expected 16 files, found: $(ls -a figs_formation)"
# shellcheck disable=SC2046
"$py" "$src/tests/scripts/check_png.py" $(cat printed_formation.txt) || fail "followers: invalid PNG"

# What plot.py reads from it (block and flow style YAML).
"$py" "$src/tests/scripts/followers_fixture.py" turn.h5 formation_flow.h5 --flow
"$py" - "$src/scripts/plot.py" formation.h5 formation_flow.h5 <<'PY' || fail "followers: what was read"
import importlib.util, sys
import numpy as np
spec = importlib.util.spec_from_file_location("plot", sys.argv[1])
plot = importlib.util.module_from_spec(spec); spec.loader.exec_module(plot)

def check(path):
    r = plot.read_result(path)
    assert r["followers"] == ["f1", "wing_2"], r["followers"]
    assert list(r["controllers"]) == ["smpc", "mmpc"], list(r["controllers"])
    s = r["follower_settings"]
    assert s["f1"] == {"target_m": (-50.0, -50.0), "speed_limits_mps": (35.0, 45.0),
                       "turn_rate_limits_radps": (-0.1, 0.1)}, s["f1"]
    assert s["wing_2"] == {"target_m": (-50.0, 50.0), "speed_limits_mps": (30.0, 50.0),
                           "turn_rate_limits_radps": (-0.1, 0.1)}, s["wing_2"]
    for cn, formation in r["controllers"].items():
        assert list(formation["separation"]) == ["leader-f1", "leader-wing_2", "f1-wing_2"]
        assert list(formation["followers"]) == ["f1", "wing_2"]
        f1, w2 = formation["followers"]["f1"], formation["followers"]["wing_2"]
        assert "target/x" in f1 and "target/x" not in w2
        assert f1["target/x"][0] == -50.0 and f1["target/x"][-1] == -40.0
        assert ("weights" in f1) == (cn == "mmpc")
    return r

for path in sys.argv[2:]:
    check(path)
PY

# A follower without any target (no entry target, no formation.target, no target datasets) and
# a formation group without separations are refused, naming what is missing.
"$py" -c "
import h5py, shutil
shutil.copy('formation.h5', 'no_target.h5')
with h5py.File('no_target.h5', 'a') as f:
    f.attrs.modify('resolved_yaml', f.attrs['resolved_yaml'].replace('target: [-50, 50]', 'speed: 40'))
shutil.copy('formation.h5', 'no_separation.h5')
with h5py.File('no_separation.h5', 'a') as f: del f['mmpc/separation']"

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
expect_input_error no_target.h5 "followers: wing_2: no target"
expect_input_error no_separation.h5 "/mmpc/separation: no separation datasets"
echo "plot_test: ok"
