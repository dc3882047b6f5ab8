#!/usr/bin/env bash
# scripts/plot.py on several files: overlaid (colour = controller, style = file, --labels),
# --controllers, the default output folder, each legend entry once, the leader's frame against
# the file's relative state, bad options (exit 2), and an interpreter without h5py (exit 3
# naming /usr/bin/python3).   Usage: plot_overlay_test.sh FORMATION_SIM SOURCE_DIR
set -euo pipefail
exe=$1 src=$2
py=/usr/bin/python3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

"$exe" run "$src/scenarios/paper_turn.yaml" --set duration=20 -o turn.h5 --quiet
"$exe" run "$src/scenarios/paper_turn.yaml" --set duration=10 --controllers smpc,mmpc,ampc,nmpc \
    -o four.h5 --quiet
"$exe" run "$src/scenarios/paper_turn.yaml" --set duration=10 --controllers smpc -o smpc.h5 --quiet

# Two files overlaid (colour = controller, style = file), two controllers kept in the order
# given: the nine figure kinds once, weights per file, each legend entry once.
"$py" "$src/scripts/plot.py" turn.h5 four.h5 -o figs_two --labels long,short \
    --controllers mmpc,smpc --dpi 60 >printed_two.txt
expected="paths relative_x relative_y speed turn_rate formation_error solve_time solve_time_hist
weights_mmpc_long weights_mmpc_short"
for f in $expected; do
  grep -qx "figs_two/$f.png" printed_two.txt || fail "overlay: figs_two/$f.png not printed ($(tr '\n' ' ' <printed_two.txt))"
done
[[ $(wc -l <printed_two.txt) -eq 10 ]] || fail "overlay: expected 10 figures, got $(cat printed_two.txt)"
# shellcheck disable=SC2046
"$py" "$src/tests/scripts/check_png.py" $(cat printed_two.txt) || fail "overlay: invalid PNG"
"$py" - "$src/scripts/plot.py" turn.h5 four.h5 <<'PY' || fail "overlay: runs, styles, legends"
import importlib.util, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
spec = importlib.util.spec_from_file_location("launcher", sys.argv[1])
launcher = importlib.util.module_from_spec(spec); spec.loader.exec_module(launcher)
plot = sys.modules["formation_sim.plot"]   # the module scripts/plot.py launches
assert launcher.make_figures is plot.make_figures
results = [plot.read_result(p) for p in sys.argv[2:]]
plot.select_controllers(results, sys.argv[2:], ["mmpc", "smpc"])
assert [list(r["controllers"]) for r in results] == [["mmpc", "smpc"]] * 2
drawn = {}
class Capture(plot._Figures):
    def save(self, fig, stem):
        legends = [a.get_legend() for a in fig.axes] + list(fig.legends)
        drawn[stem] = [[t.get_text() for t in leg.get_texts()] for leg in legends if leg]
        plt.close(fig)
real = plot._Figures
plot._Figures = Capture
plot.make_figures(results, ["long", "short"], ".")
plot._Figures = real
for stem, legends in drawn.items():
    for texts in legends:
        assert len(texts) == len(set(texts)), (stem, texts)   # no repeated legend entry
assert len(drawn["turn_rate"]) == 1, drawn["turn_rate"]
tr = drawn["turn_rate"][0]   # four runs: one panel each, one legend with the leader's turn rate
assert "leader turn rate" in tr and "MMPC (long)" in tr and "SMPC (short)" in tr, tr
assert any(t.startswith("yaw-rate limits") for t in tr), tr
# The leader's frame from the world positions and the leader's heading is the file's relative
# state (the follower's frame) rotated by the heading error psi: R(psi) (x, y).
import h5py
import numpy as np
with h5py.File(sys.argv[2]) as f:
    g = f["mmpc"]
    psi, rx, ry = (g[k][...] for k in ("relative/heading_error", "relative/x", "relative/y"))
ahead, left = plot.leader_frame(results[0]["controllers"]["mmpc"])
assert np.allclose(ahead, np.cos(psi) * rx - np.sin(psi) * ry, rtol=0, atol=1e-6)
assert np.allclose(left, np.sin(psi) * rx + np.cos(psi) * ry, rtol=0, atol=1e-6)
PY

# Without -o: <stem>_plots next to the first file.
mkdir -p sub && cp smpc.h5 sub/
"$py" "$src/scripts/plot.py" sub/smpc.h5 --dpi 40 >printed_default.txt
grep -qx "sub/smpc_plots/paths.png" printed_default.txt || fail "default folder: $(cat printed_default.txt)"
[[ $(find sub/smpc_plots -type f | wc -l) -eq 8 ]] || fail "default folder: $(ls -a sub/smpc_plots)"

# Bad options: exit 2 with a message, nothing written.
expect_option_error() {   # expect_option_error WORDS ARGS...
  local words=$1 rc=0; shift
  "$py" "$src/scripts/plot.py" "$@" -o bad_opts >out.txt 2>err.txt || rc=$?
  [[ $rc -eq 2 ]] || fail "$*: exit $rc, expected 2 ($(cat err.txt))"
  grep -qF -- "$words" err.txt || fail "$*: message lacks '$words': $(cat err.txt)"
  [[ ! -e bad_opts ]] || fail "$*: figures written for bad options"
}
expect_option_error "--labels: 1 label(s) for 2 file(s)" turn.h5 four.h5 --labels a
expect_option_error "--labels: a given twice" turn.h5 four.h5 --labels a,a
expect_option_error "--controllers: xmpc in no file" turn.h5 --controllers smpc,xmpc
expect_option_error "smpc.h5: none of --controllers mmpc" smpc.h5 turn.h5 --controllers mmpc

# An interpreter without h5py, numpy, pandas (-S: no site packages): exit 3 naming the
# interpreter to use, no traceback.
rc=0; "$py" -S "$src/scripts/plot.py" turn.h5 -o figs_nosite >out.txt 2>err.txt || rc=$?
[[ $rc -eq 3 ]] || fail "no h5py: exit $rc, expected 3 ($(cat err.txt))"
grep -q "run the script with /usr/bin/python3" err.txt && grep -q "scripts/setup.sh" err.txt ||
  fail "no h5py: message: $(cat err.txt)"
! grep -q Traceback err.txt || fail "no h5py: traceback"

echo "plot_overlay_test: ok"
