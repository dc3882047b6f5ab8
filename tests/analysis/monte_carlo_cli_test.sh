#!/usr/bin/env bash
# End-to-end tests of Monte Carlo runs (docs/monte-carlo.md): run 0 equals the single run,
# determinism across --jobs, pairing read back from the file, invalid draws refused, SIGINT writes
# the completed runs (marked), --summary-csv, and compare's p-value against scipy on the file.
# Usage: monte_carlo_cli_test.sh FORMATION_SIM SOURCE_DIR
set -uo pipefail
exe=$1
src=$2
py=/usr/bin/python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
source "$src/tests/cli_checks.sh"  # passed/failed, ok, bad, expect_exit, expect_grep
sc=$src/scenarios

# Run 0 is the single run with seed S, bit for bit (solve times are never compared by diff).
expect_exit 0 "single run" -- "$exe" run "$sc/paper_turn.yaml" --set seed=7 -o single.h5 --quiet
expect_exit 0 "4 runs from seed 7" -- "$exe" run "$sc/paper_turn.yaml" --runs 4 --first-seed 7 --jobs 2 -o mc.h5 --quiet
expect_exit 0 "run 0 equals the single run" -- "$exe" diff --rtol 0 --atol 0 single.h5 mc.h5

# A per-run metric only in the candidate is added (exit 0; --strict: a regression), one missing
# from the candidate a regression: a copy without final_error_m (h5py, result_fixture.py).
cp mc.h5 no_final.h5
/usr/bin/python3 "$src/tests/analysis/result_fixture.py" drop-metric no_final.h5 monte_carlo \
  smpc/final_error_m mmpc/final_error_m
expect_exit 0 "an added per-run metric" -- "$exe" diff no_final.h5 mc.h5
expect_grep out.txt "monte_carlo: metric mmpc/final_error_m: added: only in the candidate" "added per-run metric named"
expect_exit 1 "an added per-run metric with --strict" -- "$exe" diff --strict no_final.h5 mc.h5
expect_grep out.txt "differs from no_final.h5 in monte_carlo (" "strict: the Monte Carlo group regresses"
expect_exit 1 "a per-run metric missing from the candidate" -- "$exe" diff mc.h5 no_final.h5
expect_grep out.txt "monte_carlo: dataset smpc/final_error_m: missing in the candidate" "missing per-run metric named"

# Determinism across --jobs: every dataset but the timings equal (lateral map: varied starts).
expect_exit 0 "jobs 1" -- "$exe" run "$sc/lateral_map_mc.yaml" --runs 6 --jobs 1 -o j1.h5 --quiet
expect_exit 0 "jobs 2" -- "$exe" run "$sc/lateral_map_mc.yaml" --runs 6 --jobs 2 -o j2.h5 --quiet
expect_exit 0 "same file for jobs 1 and 2, timings aside" -- $py - j1.h5 j2.h5 <<'PY'
import sys, h5py, numpy as np
a, b = h5py.File(sys.argv[1]), h5py.File(sys.argv[2])
names = []
a.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Dataset) else None)
assert names and sorted(names) == sorted(
    [n for n in (lambda l: (b.visititems(lambda n, o: l.append(n) if isinstance(o, h5py.Dataset) else None), l)[1])([])])
timing = ("solve_time", "qp_time")
for n in names:
    if any(t in n for t in timing): continue
    assert np.array_equal(a[n][()], b[n][()], equal_nan=True), n
for k in a.attrs:  # the command lines differ by --jobs and -o, by design
    if k not in ("created_utc", "command_line"): assert np.array_equal(a.attrs[k], b.attrs[k]), k
assert a.attrs["monte_carlo_runs"] == 6
PY

# Every dataset described; seeds uint64, per-run counts int64, the run counts integers.
expect_exit 0 "descriptions and integer types in the Monte Carlo file" -- $py - j1.h5 <<'PY'
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1]); mc = f["monte_carlo"]
f.visititems(lambda n, o: isinstance(o, h5py.Dataset) and (
    str(o.attrs.get("description", "")).endswith(".") or sys.exit(f"{n}: no description")))
assert mc["seed"].dtype == np.uint64, mc["seed"].dtype
for c in ("smpc", "mmpc"):
    assert mc[c]["qp_failures"].dtype == np.int64 and mc[c]["completed"].dtype == np.int64, c
    assert mc[c]["iae_m_s"].dtype == np.float64, c
assert isinstance(mc.attrs["runs_completed"], np.int64) and mc.attrs["runs_completed"] == 6
assert isinstance(mc.attrs["first_seed"], np.uint64)
PY

# Pairing: run i's initial state and first noise sample are the same for both controllers,
# the initial state is the drawn start, and the noise differs between runs.
expect_exit 0 "pairing read back from the file" -- $py - j2.h5 <<'PY'
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1]); mc = f["monte_carlo"]
assert list(mc["seed"][()]) == [1, 2, 3, 4, 5, 6]
for k in ("initial_relative_x_m", "initial_relative_y_m", "first_noise_x_m", "first_noise_y_m"):
    assert np.array_equal(mc["smpc"][k][()], mc["mmpc"][k][()]), k
v = mc["varied"]["follower.relative"][()]
assert v.shape == (6, 2)
assert np.allclose(mc["smpc"]["initial_relative_x_m"][()], v[:, 0], atol=1e-9)
assert np.allclose(mc["smpc"]["initial_relative_y_m"][()], v[:, 1], atol=1e-9)
assert len(set(mc["smpc"]["first_noise_x_m"][()])) == 6
assert ((v[:, 0] >= -100) & (v[:, 0] <= -60) & (v[:, 1] >= -200) & (v[:, 1] <= 200)).all()
PY

# compare: the IAE p-value equals scipy.stats.wilcoxon on the file's columns.
expect_exit 0 "compare --json" -- "$exe" compare j2.h5 --json
cp out.txt j2.json
expect_exit 0 "p-values equal scipy's to 1e-9" -- $py - j2.h5 j2.json <<'PY'
import sys, json, warnings, h5py, numpy as np
from scipy import stats
warnings.simplefilter("ignore")
f = h5py.File(sys.argv[1]); mc = f["monte_carlo"]; j = json.load(open(sys.argv[2]))["monte_carlo"]
pair = j["pairs"][0]
assert (pair["a"], pair["b"]) == ("mmpc", "smpc")
for m in ("iae_m_s", "final_error_m", "overshoot_x_m"):
    s, q = mc["smpc"][m][()], mc["mmpc"][m][()]
    p = stats.wilcoxon(q, s).pvalue
    assert abs(pair["metrics"][m]["p_value"] - p) <= 1e-9 * p, (m, pair["metrics"][m]["p_value"], p)
    d = q - s
    assert abs(pair["metrics"][m]["mean_diff"] - d.mean()) <= 1e-9 * abs(d.mean())
assert pair["outcome"] in ("a_better", "b_better", "equivalent", "inconclusive")
PY

# The four verdicts, each from a Monte Carlo file constructed from a real one: 40 runs of the
# paper turn, mmpc's IAE column replaced (h5py) by smpc's times a factor per run. The p-values
# of the file's verdict equal scipy's (wilcoxon on the shifted relative differences, binomtest).
expect_exit 0 "40 runs of the paper turn, four controllers" -- "$exe" run "$sc/paper_turn_mc.yaml" \
  --runs 40 --controllers smpc,mmpc,ampc,nmpc -o four.h5 --quiet
for outcome in a_better b_better equivalent inconclusive; do
  cp four.h5 "$outcome.h5"
  $py - "$outcome.h5" "$outcome" <<'PY'
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r+"); mc = f["monte_carlo"]; s = mc["smpc"]["iae_m_s"][()]
i = np.arange(len(s))
factor = {"a_better": 0.95 + 0.001 * np.sin(i), "b_better": 1.05 + 0.001 * np.sin(i),
          "equivalent": 1.004 + 0.001 * np.sin(i), "inconclusive": 1.0 + 0.2 * np.sin(7.3 * i)}
mc["mmpc"]["iae_m_s"][...] = s * factor[sys.argv[2]]
settle = mc["mmpc"]["settle_time_s"][()]
settle[:3] = np.nan  # mmpc never settles in three runs: discordant pairs for McNemar
mc["mmpc"]["settle_time_s"][...] = settle
PY
  expect_exit 0 "compare the constructed $outcome file" -- "$exe" compare "$outcome.h5"
  case $outcome in
    a_better) want="MMPC better" ;; b_better) want="SMPC better" ;;
    equivalent) want="equivalent within ±2%" ;; inconclusive) want="inconclusive" ;;
  esac
  expect_grep out.txt "verdict (mmpc vs smpc): $want (" "$outcome: verdict '$want'"
  expect_grep out.txt "settling: MMPC settles where SMPC never does in 0 runs, SMPC where MMPC never does in 3" "$outcome: settling counted"
  "$exe" compare "$outcome.h5" --json >"$outcome.json"
  expect_exit 0 "$outcome: TOST and McNemar p-values equal scipy's" -- $py - "$outcome.h5" "$outcome.json" "$outcome" <<'PY'
import sys, json, warnings, h5py, numpy as np
from scipy import stats
warnings.simplefilter("ignore")
f = h5py.File(sys.argv[1]); mc = f["monte_carlo"]; p = json.load(open(sys.argv[2]))["monte_carlo"]["pairs"][0]
assert p["outcome"] == sys.argv[3], p["outcome"]
s, m = mc["smpc"]["iae_m_s"][()], mc["mmpc"]["iae_m_s"][()]
r = (m - s) / s
tol = 0.02
want = {"p_a_lower_beyond_tolerance": stats.wilcoxon(r + tol, alternative="less").pvalue,
        "p_a_higher_beyond_tolerance": stats.wilcoxon(r - tol, alternative="greater").pvalue,
        "p_tost": max(stats.wilcoxon(r + tol, alternative="greater").pvalue,
                      stats.wilcoxon(r - tol, alternative="less").pvalue),
        "p_direction": stats.wilcoxon(m, s).pvalue}
for k, v in want.items():
    assert abs(p["iae"][k] - v) <= 1e-9 * v, (k, p["iae"][k], v)
ss, sm = mc["smpc"]["settle_time_s"][()], mc["mmpc"]["settle_time_s"][()]
b_only = int(np.sum(np.isfinite(ss) & np.isnan(sm))); a_only = int(np.sum(np.isfinite(sm) & np.isnan(ss)))
assert (p["settling"]["a_only"], p["settling"]["b_only"]) == (a_only, b_only) == (0, 3)
v = stats.binomtest(a_only, a_only + b_only).pvalue
assert abs(p["settling"]["p_mcnemar"] - v) <= 1e-9 * v, (p["settling"], v)
if sys.argv[3] == "inconclusive":
    assert p["iae"]["runs_to_decide"] > 40, p["iae"]
PY
done
expect_grep inconclusive.json "runs would decide" "inconclusive: says how many runs would decide it"
expect_grep equivalent.json "MMPC worse than SMPC by 0.4" "equivalent: the small difference and its direction"

# Any pair and Holm: --baseline smpc tests the three others; each p-value family Holm-adjusted.
expect_exit 0 "--baseline smpc" -- "$exe" compare four.h5 --baseline smpc --json
cp out.txt baseline.json
expect_exit 0 "three pairs, Holm-adjusted" -- $py - baseline.json <<'PY'
import sys, json
j = json.load(open(sys.argv[1]))["monte_carlo"]
pairs = j["pairs"]
assert [(p["a"], p["b"]) for p in pairs] == [("mmpc", "smpc"), ("ampc", "smpc"), ("nmpc", "smpc")]
assert j["holm_pairs"] == 3
for key in ("p_direction", "p_tost"):
    raw = [p["iae"][key] for p in pairs]
    order = sorted(range(3), key=lambda i: raw[i])
    adj, run = [0.0] * 3, 0.0
    for rank, i in enumerate(order):
        run = max(run, min(1.0, (3 - rank) * raw[i])); adj[i] = run
    for p, a in zip(pairs, adj):
        assert abs(p["iae"]["holm"][key] - a) <= 1e-12 * max(a, 1e-300), (key, p["iae"]["holm"][key], a)
PY
expect_exit 0 "--pair nmpc,ampc" -- "$exe" compare four.h5 --pair nmpc,ampc
expect_grep out.txt "verdict (nmpc vs ampc): " "--pair: the pair's verdict"
expect_exit 2 "--pair with a controller not flown" -- "$exe" compare j2.h5 --pair ampc,smpc
expect_grep err.txt "the file has no controller 'ampc' (it has smpc, mmpc)" "names the missing controller"
expect_exit 1 "--expect mmpc-better on the equivalent file" -- "$exe" compare equivalent.h5 --expect mmpc-better
expect_exit 0 "--expect no-worse on the equivalent file" -- "$exe" compare equivalent.h5 --expect no-worse

# plot.py adds the Monte Carlo figures, the map over the varied start among them.
expect_exit 0 "plot.py on a Monte Carlo file" -- $py "$src/scripts/plot.py" j2.h5 -o figs
for f in mc_iae_difference mc_paired_iae mc_metrics mc_map_follower_relative; do
  expect_exit 0 "figure $f" -- test -s "figs/$f.png"
done

# The block, --set and --runs: the flag overrides the block.
expect_exit 0 "--set monte_carlo.runs=3" -- "$exe" run "$sc/paper_straight.yaml" --set monte_carlo.runs=3 -o s3.h5 --quiet --summary-csv sum.csv
expect_exit 0 "--runs over the block" -- "$exe" run "$sc/paper_straight_mc.yaml" --runs 2 -o s2.h5 --quiet --summary-csv sum2.csv
expect_exit 0 "run counts" -- $py -c "
import h5py
assert h5py.File('s3.h5').attrs['monte_carlo_runs'] == 3
assert h5py.File('s2.h5').attrs['monte_carlo_runs'] == 2"
expect_grep sum.csv "iae_m_s_mean" "summary CSV has the means"
expect_grep sum.csv "iae_p_value" "summary CSV has the IAE p-value"
expect_exit 0 "summary CSV: one row per controller" -- test "$(wc -l < sum.csv)" -eq 3

# Invalid draws are refused before anything flies, naming run, key and value.
cat > bad_draw.yaml <<YAML
include: [$sc/paper_straight.yaml]
monte_carlo: {runs: 5, vary: {leader.speed: {uniform: [-5, -1]}}}
YAML
expect_exit 2 "invalid draw refused" -- "$exe" run bad_draw.yaml -o bad.h5
expect_grep err.txt "monte_carlo run 0: vary leader.speed drew -" "names run, key and value"
expect_exit 0 "no file written" -- test ! -e bad.h5
cat > bad_key.yaml <<YAML
include: [$sc/paper_straight.yaml]
monte_carlo: {vary: {leader.sped: {uniform: [20, 30]}}}
YAML
expect_exit 2 "unknown vary key" -- "$exe" run bad_key.yaml -o bad.h5
expect_grep err.txt "did you mean 'speed'" "suggests the key"
cat > bad_index.yaml <<YAML
include: [$sc/paper_turn.yaml]
monte_carlo:
  runs: 2
  vary:
    "leader.path[7].turn_rate": {normal: [0.015, 0.001]}
YAML
expect_exit 2 "missing list item" -- "$exe" run bad_index.yaml -o bad.h5
expect_grep err.txt "monte_carlo run 0: vary leader.path[7].turn_rate" "names the item"
cat > good_index.yaml <<YAML
include: [$sc/paper_turn.yaml]
monte_carlo:
  runs: 2
  vary:
    leader.path[1].turn_rate: {normal: [0.015, 0.001]}
    sensors.leader_position_noise: {choice: [0.25, 0.5]}
YAML
expect_exit 0 "list item and choice varied" -- "$exe" run good_index.yaml -o good.h5 --quiet
expect_exit 0 "check prints the block" -- "$exe" check good_index.yaml
expect_grep out.txt "\"leader.path[1].turn_rate\": {normal: [0.015, 0.001]}" "resolved YAML keeps vary"

# SIGINT: the runs completed so far are written beside the output (int.partial.h5), marked;
# exit 130; int.h5 itself is never written.
"$exe" run "$sc/paper_turn.yaml" --runs 3000 --jobs 2 -o int.h5 --quiet 2>int_err.txt &
pid=$!
sleep 3
kill -INT $pid
wait $pid
rc=$?
if [ $rc -eq 130 ]; then ok "SIGINT exit 130"; else bad "SIGINT exit $rc"; cat int_err.txt; fi
expect_exit 0 "interrupted file marked" -- $py -c "
import h5py
f = h5py.File('int.partial.h5'); mc = f['monte_carlo']; n = f.attrs['monte_carlo_runs']
assert 0 < n < 3000, n
assert mc.attrs['completed'] == 0 and mc.attrs['status_text'].startswith('interrupted'), mc.attrs['status_text']
assert len(mc['seed']) == n and len(mc['smpc']['iae_m_s']) == n
assert (mc['smpc']['completed'][()] == 1).all()"
if [ ! -e int.h5 ]; then ok "interrupted: nothing at -o"; else bad "interrupted: int.h5 written"; fi
expect_exit 0 "compare reads the interrupted file" -- "$exe" compare int.partial.h5
expect_grep out.txt "interrupted" "compare says it was interrupted"

# Formations: a followers: scenario's runs keep the formation totals (docs/monte-carlo.md,
# "Formations"). Each run's values equal the totals computed here from the single run of that
# seed (its follower entries and separation datasets), bit for bit; run 0 is that single run;
# compare gives the paired verdict on the totals. Ideal link: every follower settles (the latest
# settle time finite); a lossy one: packets_lost counts and some follower never settles (NaN).
for link in ideal lossy; do
fset=(--set duration=60)
[[ $link == lossy ]] && fset+=(--set datalink.loss_probability=0.1 --set datalink.mean_burst_length=2)
expect_exit 0 "formation $link: 3 runs from seed 5" -- "$exe" run "$sc/crossing_swap.yaml" \
  "${fset[@]}" --runs 3 --first-seed 5 --jobs 2 -o fmc.h5 --quiet
for i in 0 1 2; do
  expect_exit 0 "formation $link: single run of seed $((5 + i))" -- "$exe" run \
    "$sc/crossing_swap.yaml" "${fset[@]}" --set seed=$((5 + i)) -o "fsingle$i.h5" --quiet
done
expect_exit 0 "formation $link: run 0 equals the single run" -- "$exe" diff --rtol 0 --atol 0 \
  fsingle0.h5 fmc.h5
expect_exit 0 "formation $link: every run's totals equal the single run's, bit for bit" -- \
  $py - "$link" <<'PY'
import math, sys, h5py
link = sys.argv[1]
followers = ['f1', 'f2', 'f3', 'f4']  # crossing_swap.yaml's order
def total(rule, xs):
    if rule == 'sum':
        s = 0.0
        for x in xs: s += x
        return s
    if rule == 'max': return math.nan if any(math.isnan(x) for x in xs) else max(xs)
    if rule == 'latest': return math.nan if any(math.isnan(x) for x in xs) else max([0.0] + xs)
    if rule == 'all': return 1.0 if all(x == 1 for x in xs) else 0.0
    raise ValueError(rule)
rules = {'settle_time_s': 'latest', 'iae_m_s': 'sum', 'final_error_m': 'max',
         'overshoot_x_m': 'max', 'overshoot_y_m': 'max', 'qp_failures': 'sum',
         'speed_command_rms_rate_mps2': 'max', 'turn_rate_command_rms_rate_rps2': 'max',
         'packets_lost': 'sum', 'completed': 'all'}
mc = h5py.File('fmc.h5', 'r')['monte_carlo']
controllers = sorted({k for k in mc if k not in ('seed', 'varied')})
assert controllers == ['ampc', 'mmpc', 'nmpc', 'smpc'], controllers
checked = 0
settles = []  # every follower's settle time, for the NaN rule below
for i in range(3):
    assert int(mc['seed'][i]) == 5 + i
    single = h5py.File('fsingle%d.h5' % i, 'r')
    for c in controllers:
        got = lambda m: float(mc[c][m][i])
        for m, rule in rules.items():
            xs = [float(single[c][f].attrs[m]) for f in followers]
            want = total(rule, xs)
            assert got(m) == want or (math.isnan(got(m)) and math.isnan(want)), (i, c, m, got(m), want)
            checked += 1
        # min separation: over every pair of aircraft (the formation group's datasets and attribute)
        pairs = [float(d[()].min()) for d in single[c]['separation'].values()]
        assert len(pairs) == 10, len(pairs)  # leader and 4 followers
        assert got('min_separation_m') == min(pairs) == single[c].attrs['min_separation_m']
        assert got('min_separation_m') < min(single[c][f].attrs['min_separation_m'] for f in followers)
        f1 = single[c]['f1']  # the pairing checks: the first follower's
        assert got('initial_relative_x_m') == f1['relative/x'][0]
        assert got('initial_relative_y_m') == f1['relative/y'][0]
        assert got('first_noise_x_m') == f1['relative_measured/x'][0] - f1['leader/x'][0]
        assert got('first_noise_y_m') == f1['relative_measured/y'][0] - f1['leader/y'][0]
        checked += 7
    # the totals are not degenerate: settled (ideal) or counted losses and a NaN (lossy)
    settles += [float(single[c][f].attrs['settle_time_s']) for c in controllers for f in followers]
    if link == 'ideal':
        assert all(math.isfinite(float(mc[c]['settle_time_s'][i])) for c in controllers)
    else:
        assert all(float(mc[c]['packets_lost'][i]) > 0 for c in controllers)
assert len(set(float(x) for x in mc['smpc']['iae_m_s'][()])) == 3
if link == 'lossy':  # followers that settle and ones that never do: the NaN rule is exercised
    assert any(math.isnan(x) for x in settles) and any(math.isfinite(x) for x in settles)
print('checked', checked)
PY
expect_exit 0 "formation $link: compare on the Monte Carlo file" -- "$exe" compare fmc.h5
expect_grep out.txt "verdict (mmpc vs smpc): " "formation $link: compare gives the paired verdict"
expect_grep out.txt "; 3 runs" "formation $link: the verdict over the 3 runs"
done

# A follower of the list varied by its index: the first follower's start, read back as the
# pairing check initial_relative_x_m of every controller; the single follower: key is refused.
cat >fvary.yaml <<YAML
include: [$sc/crossing_swap.yaml]
duration: 20
monte_carlo:
  runs: 3
  vary: {"followers[0].relative": {uniform: [[-60, 30], [-40, 50]]}}
YAML
expect_exit 0 "formation: vary followers[0].relative" -- "$exe" run fvary.yaml -o fvary.h5 --quiet
expect_exit 0 "formation: the drawn start is the first follower's" -- $py - <<'PY'
import h5py
mc = h5py.File('fvary.h5', 'r')['monte_carlo']
drawn = mc['varied/followers[0].relative'][()]
assert drawn.shape == (3, 2) and len(set(drawn[:, 0])) == 3, drawn
for c in ('smpc', 'mmpc', 'ampc', 'nmpc'):
    assert list(mc[c]['initial_relative_x_m'][()]) == list(drawn[:, 0]), c
    assert list(mc[c]['initial_relative_y_m'][()]) == list(drawn[:, 1]), c
PY
sed 's/"followers\[0\].relative"/follower.relative/' fvary.yaml >fvary_bad.yaml
expect_exit 2 "formation: vary follower.relative refused" -- "$exe" run fvary_bad.yaml -o no.h5 --quiet
expect_grep err.txt "monte_carlo run 0: vary follower.relative drew" "formation: the refused key named"

echo "monte carlo cli: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
