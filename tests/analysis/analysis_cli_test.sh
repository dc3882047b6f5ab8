#!/usr/bin/env bash
# End-to-end tests of `formation-sim compare` and `formation-sim diff`. Result
# files are real runs, changed where a case needs it with h5py (result_fixture.py): the verdicts
# and differences expected below follow from the values written, by the definitions.
# Usage: analysis_cli_test.sh FORMATION_SIM SOURCE_DIR
set -uo pipefail
exe=$1
src=$2
fixture="/usr/bin/python3 $src/tests/analysis/result_fixture.py"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
source "$src/tests/cli_checks.sh"  # passed/failed, ok, bad, expect_exit, expect_grep
verdict_case() {  # verdict_case FILE VERDICT EXIT_MMPC_BETTER EXIT_NO_WORSE [compare options]
  local file=$1 verdict=$2 e_better=$3 e_noworse=$4
  shift 4
  expect_exit 0 "compare $file $*" -- "$exe" compare "$file" "$@"
  expect_grep out.txt "verdict (mmpc vs smpc, one run): $verdict (" "$file $*: verdict '$verdict'"
  expect_exit "$e_better" "$file $*: --expect mmpc-better" -- "$exe" compare "$file" "$@" --expect mmpc-better
  expect_exit "$e_noworse" "$file $*: --expect no-worse" -- "$exe" compare "$file" "$@" --expect no-worse
}

# A real result, noise-free paper turn, and an identical rerun.
"$exe" run "$src/scenarios/paper_turn.yaml" -o base.h5 --quiet --set sensors.leader_position_noise=0
"$exe" run "$src/scenarios/paper_turn.yaml" -o rerun.h5 --quiet --set sensors.leader_position_noise=0
[ -f base.h5 ] && [ -f rerun.h5 ] || { echo "FAILED: could not run the scenario"; exit 1; }

# --- compare -------------------------------------------------------------------------------
expect_exit 0 "compare a real result" -- "$exe" compare base.h5
expect_grep out.txt "mmpc/smpc" "table has the ratio column"
expect_grep out.txt "iae_m_s" "table has the iae row"
tail -2 out.txt | head -1 | grep -q "^completed" && ok "completed is the last row" || bad "completed row"

# Hand-set IAE and settle times on copies of the real file.
cp base.h5 smpc_wins.h5
$fixture set-metrics smpc_wins.h5 smpc iae_m_s=600 settle_time_s=30
$fixture set-metrics smpc_wins.h5 mmpc iae_m_s=700 settle_time_s=30
verdict_case smpc_wins.h5 "SMPC better in this run" 1 1

cp base.h5 mmpc_wins.h5
$fixture set-metrics mmpc_wins.h5 smpc iae_m_s=700 settle_time_s=31.6
$fixture set-metrics mmpc_wins.h5 mmpc iae_m_s=600 settle_time_s=31.4
verdict_case mmpc_wins.h5 "MMPC better in this run" 0 0

# 690 is 1.43% below 700: a tie at the default 2%, an MMPC win at 1%.
cp base.h5 tie.h5
$fixture set-metrics tie.h5 smpc iae_m_s=700 settle_time_s=30
$fixture set-metrics tie.h5 mmpc iae_m_s=690 settle_time_s=30
verdict_case tie.h5 "no winner in this run" 1 0
verdict_case tie.h5 "MMPC better in this run" 0 0 --tolerance 0.01

# A lower IAE does not win when that controller never settles (NaN).
cp base.h5 never.h5
$fixture set-metrics never.h5 smpc iae_m_s=700 settle_time_s=30
$fixture set-metrics never.h5 mmpc iae_m_s=600 settle_time_s=nan
verdict_case never.h5 "no winner in this run" 1 0
expect_grep out.txt "mmpc never" "never-settled shown as 'never'"

# --json: parsed back and checked against h5py's reading of the same file.
for f in base smpc_wins mmpc_wins tie never; do
  case $f in
    smpc_wins) v="SMPC better in this run" ;; mmpc_wins) v="MMPC better in this run" ;; *) v="no winner in this run" ;;
  esac
  "$exe" compare $f.h5 --json >$f.json
  if $fixture check-json $f.json $f.h5 "$v" 0.02; then ok "--json of $f"; else bad "--json of $f"; fi
done
"$exe" compare tie.h5 --json --tolerance 0.01 >tie01.json
$fixture check-json tie01.json tie.h5 "MMPC better in this run" 0.01 && ok "--json tolerance 0.01" || bad "--json tolerance 0.01"
expect_exit 1 "--json --expect not met" -- "$exe" compare smpc_wins.h5 --json --expect no-worse
/usr/bin/python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); sys.exit(0 if d["expect_met"] is False and d["expect"]=="no-worse" else 1)' out.txt \
  && ok "--json records expect_met false" || bad "--json expect_met"

# Only one controller: a table, no verdict; --expect then cannot be checked (exit 2).
"$exe" run "$src/scenarios/paper_turn.yaml" -o only_mmpc.h5 --quiet --controllers mmpc --set sensors.leader_position_noise=0
expect_exit 0 "compare a file with mmpc only" -- "$exe" compare only_mmpc.h5
expect_grep out.txt "verdict (mmpc vs smpc, one run): none (the file has no smpc group)" "says there is no verdict"
expect_exit 2 "--expect without smpc" -- "$exe" compare only_mmpc.h5 --expect no-worse
expect_grep err.txt "the file has no smpc group" "--expect without smpc: message"
"$exe" compare only_mmpc.h5 --json >only.json
$fixture check-json only.json only_mmpc.h5 null 0.02 && ok "--json with no verdict" || bad "--json with no verdict"

# One run is not a test: the verdict says so and points to --runs, and never claims significance.
expect_exit 0 "compare one run" -- "$exe" compare tie.h5
expect_grep out.txt "one draw of the noise against the tolerance, not a significance test: fly paired runs with run --runs 200" "single-run verdict says it is no test"
grep -i "significant difference" out.txt && bad "single run claims (no) significance" || ok "single run claims no significance"

# Any pair: --pair A,B (repeatable) and --baseline B; unknown controllers are input errors.
"$exe" run "$src/scenarios/paper_turn.yaml" -o four.h5 --quiet --controllers smpc,mmpc,ampc,nmpc \
  --set sensors.leader_position_noise=0 --set duration=40
$fixture set-metrics four.h5 ampc iae_m_s=600 settle_time_s=30
$fixture set-metrics four.h5 nmpc iae_m_s=700 settle_time_s=30
$fixture set-metrics four.h5 smpc iae_m_s=700 settle_time_s=30
$fixture set-metrics four.h5 mmpc iae_m_s=690 settle_time_s=30
expect_exit 0 "--pair ampc,nmpc --pair mmpc,smpc" -- "$exe" compare four.h5 --pair ampc,nmpc --pair mmpc,smpc
expect_grep out.txt "verdict (ampc vs nmpc, one run): AMPC better in this run (IAE ampc/nmpc 0.8571" "--pair: first pair"
expect_grep out.txt "verdict (mmpc vs smpc, one run): no winner in this run (IAE mmpc/smpc 0.9857" "--pair: second pair"
expect_exit 0 "--baseline nmpc --json" -- "$exe" compare four.h5 --baseline nmpc --json
/usr/bin/python3 - out.txt <<'PY' && ok "--baseline: every other controller against it, in file order" || bad "--baseline --json"
import json, sys
d = json.load(open(sys.argv[1]))
got = [(p["a"], p["b"], p["outcome"]) for p in d["pairs"]]
want = [("smpc", "nmpc", "no_winner"), ("mmpc", "nmpc", "no_winner"), ("ampc", "nmpc", "a_better")]
assert got == want, got
assert d["verdict"] == "no winner in this run" and "not a significance test" in d["verdict_kind"]
PY
expect_exit 2 "--pair with an unknown controller" -- "$exe" compare four.h5 --pair mmpc,xmpc
expect_grep err.txt "four.h5: --pair mmpc,xmpc: the file has no controller 'xmpc' (it has smpc, mmpc, ampc, nmpc)" "unknown controller named"
expect_exit 2 "--pair malformed" -- "$exe" compare four.h5 --pair mmpc
expect_grep err.txt "--pair mmpc: expected two controllers as A,B" "malformed --pair named"
expect_exit 2 "--pair and --baseline together" -- "$exe" compare four.h5 --pair mmpc,smpc --baseline smpc

# Unusable input: exit 2 and the file named.
$fixture non-result other.h5
echo "not hdf5 at all" >text.h5
expect_exit 2 "compare a non-result HDF5 file" -- "$exe" compare other.h5
expect_grep err.txt "'other.h5': not a formation-sim result file" "non-result message"
expect_exit 2 "compare a text file" -- "$exe" compare text.h5
expect_grep err.txt "'text.h5': not an HDF5 file" "text file message"
expect_exit 2 "compare a missing file" -- "$exe" compare missing.h5
expect_grep err.txt "'missing.h5': no such file" "missing file message"
expect_exit 2 "compare --tolerance 1.5" -- "$exe" compare base.h5 --tolerance 1.5
expect_exit 2 "compare --expect bogus" -- "$exe" compare base.h5 --expect bogus

# --- diff ----------------------------------------------------------------------------------
expect_exit 0 "diff an identical rerun" -- "$exe" diff base.h5 rerun.h5
expect_grep out.txt "diff: equal within tolerance: 2 groups" "identical rerun: final line"
expect_exit 0 "diff a file with itself --metrics-only" -- "$exe" diff base.h5 rerun.h5 --metrics-only

# One value of one dataset changed by 0.01 m (> 1e-12 + 1e-9 * 50 m).
cp base.h5 perturbed.h5
$fixture perturb perturbed.h5 mmpc relative/x 123 0.01
expect_exit 1 "diff catches a perturbed value" -- "$exe" diff base.h5 perturbed.h5
expect_grep out.txt "mmpc: 1 of " "perturbed: one dataset counted"
expect_grep out.txt "datasets differ; first: relative/x[123]: baseline " "perturbed: dataset and index named"
expect_grep out.txt "difference 0.01 " "perturbed: the difference printed"
expect_grep out.txt "smpc: equal" "perturbed: the other controller equal"
expect_grep out.txt "diff: REGRESSION" "perturbed: final line"
expect_exit 0 "--metrics-only ignores the dataset" -- "$exe" diff base.h5 perturbed.h5 --metrics-only
expect_exit 0 "--atol 0.02 accepts it" -- "$exe" diff base.h5 perturbed.h5 --atol 0.02

# A change inside the default tolerance: 1e-11 m on |x| >= 50 m (allowed >= 5e-8).
cp base.h5 tiny.h5
$fixture perturb tiny.h5 smpc relative/x 200 1e-11
expect_exit 0 "a change within rtol passes" -- "$exe" diff base.h5 tiny.h5

# Solve times are not compared.
cp base.h5 timing.h5
$fixture perturb timing.h5 smpc solver/solve_time_us 5 1000
$fixture set-metrics timing.h5 smpc solve_time_max_us=12345 qp_time_p99_us=999
expect_exit 0 "solve times are excluded" -- "$exe" diff base.h5 timing.h5

# A metric change is caught, also with --metrics-only.
cp base.h5 metric.h5
$fixture set-metrics metric.h5 smpc iae_m_s=1
expect_exit 1 "a metric change is caught" -- "$exe" diff base.h5 metric.h5 --metrics-only
expect_grep out.txt "smpc: metric iae_m_s: baseline " "metric change named"

# A missing controller is a regression; unusable input is exit 2.
expect_exit 1 "a missing controller" -- "$exe" diff base.h5 only_mmpc.h5
expect_grep out.txt "smpc: only in the baseline" "missing controller named"
# A controller only in the candidate is an addition (exit 0), a regression with --strict.
expect_exit 0 "an added controller is not a regression" -- "$exe" diff only_mmpc.h5 base.h5
expect_grep out.txt "smpc: added: only in the candidate" "added controller named"
expect_grep out.txt "1 group added in the candidate" "added controller counted"
expect_exit 1 "an added controller with --strict" -- "$exe" diff only_mmpc.h5 base.h5 --strict
expect_grep out.txt "differs from only_mmpc.h5 in smpc" "strict regression names the added controller"
# A metric only in the candidate (a baseline from before it existed) is added: exit 0, a
# regression with --strict; one missing from the candidate is a regression.
cp base.h5 no_rms.h5
$fixture drop-metric no_rms.h5 smpc rms_steady_m
$fixture drop-metric no_rms.h5 mmpc rms_steady_m
expect_exit 0 "an added metric is not a regression" -- "$exe" diff no_rms.h5 base.h5
expect_grep out.txt "smpc: metric rms_steady_m: added: only in the candidate" "added metric named"
expect_grep out.txt "smpc: equal (" "the group with an added metric is equal"
expect_grep out.txt "; 2 metrics added in the candidate (" "added metrics counted"
expect_exit 1 "an added metric with --strict" -- "$exe" diff no_rms.h5 base.h5 --strict
expect_grep out.txt "smpc: metric rms_steady_m: added: only in the candidate (a regression with --strict)" "strict added metric named"
expect_grep out.txt "differs from no_rms.h5 in smpc, mmpc (" "strict regression names the groups"
expect_exit 1 "a metric missing from the candidate" -- "$exe" diff base.h5 no_rms.h5
expect_grep out.txt "smpc: metric rms_steady_m: missing in the candidate" "missing metric named"
expect_grep out.txt "differs from base.h5 in smpc, mmpc (" "missing metric is a regression"
expect_exit 2 "diff a non-result HDF5 file" -- "$exe" diff base.h5 other.h5
expect_grep err.txt "'other.h5': not a formation-sim result file" "diff non-result message"
expect_exit 2 "diff a text file" -- "$exe" diff text.h5 base.h5
expect_exit 2 "diff a missing file" -- "$exe" diff base.h5 missing.h5
expect_exit 2 "diff --rtol -1" -- "$exe" diff base.h5 rerun.h5 --rtol -1
expect_exit 2 "diff with one file" -- "$exe" diff base.h5

# Help texts state the defaults.
"$exe" diff --help >help.txt 2>&1
grep -q "1e-09" help.txt && grep -q "1e-12" help.txt && ok "diff --help gives the default tolerances" || { bad "diff --help defaults"; cat help.txt; }

echo "passed $passed, failed $failed"
[ "$failed" -eq 0 ]
