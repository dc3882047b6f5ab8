#!/usr/bin/env bash
# End-to-end tests of the formation-sim command line with an independent reader
# of the result file (h5py, tests/cli/check_result.py). Usage: cli_test.sh FORMATION_SIM SOURCE_DIR
set -uo pipefail
exe=$1
src=$2
check="/usr/bin/python3 $src/tests/cli/check_result.py"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
source "$src/tests/cli_checks.sh"  # passed/failed, ok, bad, expect_exit, expect_grep

# 1. The paper's turn scenario: the whole result layout of docs/result-format.md.
expect_exit 0 "run paper_turn" -- "$exe" run "$src/scenarios/paper_turn.yaml" -o out.h5
if $check layout out.h5 smpc mmpc; then ok "layout of out.h5"; else bad "layout of out.h5"; fi
grep -q "mmpc" out.txt && grep -q "settle_s" out.txt && ok "summary table printed" || bad "summary table"
# The command line (argv, shell-quoted) and every included file's text, by its path relative to
# the scenario's folder; nested includes too (a.yaml -> sub/b.yaml -> ../configs/paper.yaml).
if $check includes out.h5 "$src/scenarios" ../configs/paper.yaml; then ok "included file stored"; else bad "included file stored"; fi
mkdir -p "nest/sub"
printf 'include: [../configs/paper.yaml]\nmpc: {horizon: 5}\n' >nest/sub/b.yaml
mkdir -p configs nest/configs && cp "$src/configs/paper.yaml" nest/configs/paper.yaml
printf 'include: [sub/b.yaml, configs/paper.yaml]\nname: nested\nduration: 5\nleader: {position: [0, 0], heading: 0}\nfollower: {relative: [-20, -20]}\nformation: {target: [-10, -10]}\n' >nest/a.yaml
expect_exit 0 "run nested includes" -- "$exe" run nest/a.yaml -o "it's here.h5" --set 'name=two words' --quiet
if $check includes "it's here.h5" nest sub/b.yaml configs/paper.yaml; then ok "nested includes stored once each"; else bad "nested includes"; fi
if $check command_line "it's here.h5" run nest/a.yaml -o "it's here.h5" --set 'name=two words' --quiet; then
  ok "command_line round-trips through shell quoting"; else bad "command_line"; fi
if h5dump -H out.h5 >/dev/null 2>&1; then ok "h5dump reads it"; else bad "h5dump cannot read out.h5"; fi

# 2. Same command (scenario, seed, -o), run in another folder: identical data (timing figures
# and created_utc aside), the command line included.
mkdir -p again && (cd again && "$exe" run "$src/scenarios/paper_turn.yaml" -o out.h5 >/dev/null)
if $check same out.h5 again/out.h5; then ok "same seed, same data"; else bad "same seed, same data"; fi

# 3. --set and noise-free runs.
expect_exit 0 "run with --set" -- "$exe" run "$src/scenarios/paper_turn.yaml" -o set.h5 \
  --set mpc.horizon=10 --set sensors.leader_position_noise=0
if $check noise_free set.h5; then ok "noise 0 via --set"; else bad "noise 0 via --set"; fi
$check attr set.h5 resolved_yaml >resolved_set.yaml
grep -Eq "horizon: 10" resolved_set.yaml && ok "resolved_yaml has horizon 10" || bad "resolved_yaml horizon"

# 4. --controllers subset.
expect_exit 0 "run --controllers mmpc" -- "$exe" run "$src/scenarios/paper_straight.yaml" -o mmpc.h5 --controllers mmpc
if $check layout mmpc.h5 mmpc; then ok "only the mmpc group"; else bad "only the mmpc group"; fi
expect_exit 2 "unknown controller" -- "$exe" run "$src/scenarios/paper_straight.yaml" -o nope.h5 --controllers foo
[ ! -e nope.h5 ] && ok "no file for unknown controller" || bad "file written for unknown controller"
# The controller list as `formation-sim help run` prints it, one "  NAME  description" a line.
controllers=$("$exe" help run | sed -n '/^Controllers (/,/^[^ ]/s/^  \([a-z0-9_]*\)  .*/\1/p' |
  paste -sd, - | sed 's/,/, /g')
[[ -n "$controllers" ]] && ok "help run lists the controllers" || bad "help run lists the controllers"
grep -qF "expected one of $controllers, found 'foo'" err.txt && ok "controller message" || bad "controller message"

# 5. --summary-csv appends rows; the header is written once.
"$exe" run "$src/scenarios/paper_straight.yaml" -o s1.h5 --quiet --summary-csv sweep.csv --set mpc.e_max=2
"$exe" run "$src/scenarios/paper_straight.yaml" -o s2.h5 --quiet --summary-csv sweep.csv --set mpc.e_max=10
lines=$(wc -l <sweep.csv)
[ "$lines" -eq 5 ] && ok "summary csv has header + 4 rows" || { bad "summary csv has $lines lines"; cat sweep.csv; }
head -1 sweep.csv | grep -q "^scenario,controller,mpc.e_max,completed,settle_time_s" && ok "csv header" || { bad "csv header"; head -1 sweep.csv; }
# Every number in the shortest text that reads back to the same double (31.2, not
# 31.200000000000003): Python's repr is that shortest form (integers without ".0").
/usr/bin/python3 - sweep.csv <<'PY' && ok "csv numbers in the shortest round-trip form" || bad "csv number form"
import csv, math, sys
rows = list(csv.reader(open(sys.argv[1])))
for row in rows[1:]:
    for cell in row[3:]:
        v = float(cell)
        if math.isnan(v):
            continue
        r = repr(v)
        if cell not in (r, r[:-2] if r.endswith(".0") else r):
            print("not shortest:", cell, "vs", r)
            sys.exit(1)
PY

# 6. check prints the resolved scenario, which loads back to itself.
expect_exit 0 "check" -- "$exe" check "$src/scenarios/paper_turn.yaml" --set mpc.horizon=7
cp out.txt resolved.yaml
grep -q "horizon: 7" resolved.yaml && ok "check applies --set" || bad "check applies --set"
"$exe" check resolved.yaml >resolved2.yaml 2>&1
# The name is the file's own; everything else must round-trip.
if diff <(grep -v '^name:' resolved.yaml) <(grep -v '^name:' resolved2.yaml) >/dev/null; then
  ok "resolved YAML round-trips"; else bad "resolved YAML round-trips"; diff resolved.yaml resolved2.yaml; fi

# 7. Unwritable destination: exit 3 before simulating, nothing left behind.
expect_exit 3 "missing output folder" -- "$exe" run "$src/scenarios/paper_straight.yaml" -o no/such/dir/x.h5
[ ! -e no ] && ok "nothing created for a missing folder" || bad "something created"

# 8. Overwriting replaces the file; no temporary files are left anywhere.
"$exe" run "$src/scenarios/paper_straight.yaml" -o out.h5 --quiet
$check attr out.h5 scenario_name >name.txt
grep -q paper_straight name.txt && ok "overwrite replaced the file" || bad "overwrite"
leftovers=$(find . -name '.*tmp*' | wc -l)
[ "$leftovers" -eq 0 ] && ok "no temporary files" || bad "temporary files left: $(find . -name '.*tmp*')"

# 9. Usage errors exit 2.
expect_exit 2 "no subcommand" -- "$exe"
expect_exit 2 "missing scenario file" -- "$exe" run does_not_exist.yaml -o x.h5
[ ! -e x.h5 ] && ok "no file for a missing scenario" || bad "file for a missing scenario"

# 10. A zero lambda that leaves a QP singular is refused with the key's location, exit 2.
printf 'include: [%s/scenarios/paper_turn.yaml]\nformation: {target: [0, 0]}\nmpc:\n  lambda_turn: 0\n' "$src" >singular.yaml
expect_exit 2 "singular QP refused" -- "$exe" run singular.yaml -o singular.h5
grep -q "singular.yaml:4:3: mpc.lambda_turn: expected a value that keeps every QP strictly convex, found 0" err.txt \
  && ok "singular QP message" || { bad "singular QP message"; cat err.txt; }
[ ! -e singular.h5 ] && ok "no file for a singular QP" || bad "file written for a singular QP"
expect_exit 0 "zero lambda_speed accepted" -- "$exe" run "$src/scenarios/paper_straight.yaml" -o zero.h5 --set mpc.lambda_speed=0

# 11. Four controllers, many followers, retargeting events.
expect_exit 0 "run reconfigure_vee, 4 controllers" -- "$exe" run "$src/scenarios/reconfigure_vee.yaml" -o vee.h5 \
  --summary-csv vee.csv
if $check followers vee.h5 smpc,mmpc,ampc,nmpc f1,f2,f3,f4; then ok "followers layout"; else bad "followers layout"; fi
# Events at t = 60 s = sample 300; f1 has none.
if $check target_switch vee.h5 mmpc/f4 300 -160 120; then ok "event at sample 300"; else bad "event at sample 300"; fi
grep -q "formation: min separation of any two aircraft" out.txt && grep -q "nmpc/f4" out.txt \
  && ok "formation rows in the summary" || bad "formation rows in the summary"
[ "$(grep -c '^reconfigure_vee,' vee.csv)" -eq 16 ] && grep -q '^reconfigure_vee,ampc/f2,' vee.csv \
  && ok "one CSV row per follower run" || { bad "CSV rows per follower run"; cat vee.csv; }
# The same follower flown alone (with its own event) is the same run, bit for bit.
printf 'include: [%s/configs/paper.yaml]\nduration: 140\nleader: {position: [0, 0], heading: 0}\nfollower: {relative: [-150, -80]}\nformation: {target: [-80, -60]}\nevents: [{time: 60, target: [-160, 120]}]\n' "$src" >f4_alone.yaml
expect_exit 0 "f4 alone" -- "$exe" run f4_alone.yaml -o f4.h5 --controllers mmpc,nmpc
if $check same_group vee.h5 mmpc/f4 f4.h5 mmpc && $check same_group vee.h5 nmpc/f4 f4.h5 nmpc; then
  ok "a follower of the formation equals its single run"; else bad "follower vs single run"; fi
expect_exit 0 "compare the formation" -- "$exe" compare vee.h5
grep -q "formation totals" out.txt && grep -q "nmpc" out.txt && ok "compare shows the totals and every controller" \
  || { bad "compare of a formation"; cat out.txt; }
"$exe" check "$src/scenarios/reconfigure_vee.yaml" >vee_resolved.yaml
"$exe" check vee_resolved.yaml >vee_resolved2.yaml
if diff <(grep -v '^name:' vee_resolved.yaml) <(grep -v '^name:' vee_resolved2.yaml) >/dev/null; then
  ok "followers and events round-trip through check"; else bad "followers round-trip"; fi

# help [COMMAND]: the same text as --help; the controllers and exit codes in run's.
"$exe" help run >help_run.txt 2>&1; "$exe" run --help >run_help.txt 2>&1
cmp -s help_run.txt run_help.txt && ok "help run = run --help" || bad "help run differs from run --help"
"$exe" help >help.txt 2>&1; "$exe" --help >top_help.txt 2>&1
cmp -s help.txt top_help.txt && ok "help = --help" || bad "help differs from --help"
for c in smpc mmpc ampc nmpc; do
  grep -q "$c" top_help.txt && grep -q "^  $c " run_help.txt || bad "help names $c"
done
grep -q "scenario's \`controllers:\` key" run_help.txt && grep -q "^Exit codes: 0 success" run_help.txt \
  && grep -q "130 / 143" run_help.txt && ok "run --help: the default and the exit codes" \
  || { bad "run --help footer"; cat run_help.txt; }
"$exe" help diff >help_diff.txt; "$exe" diff --help >diff_help.txt
cmp -s help_diff.txt diff_help.txt && ok "help diff = diff --help" || bad "help diff"
expect_exit 2 "help of an unknown command" -- "$exe" help frobnicate
expect_grep err.txt "expected a command (run, check, schema, compare, diff, help), found 'frobnicate'" "help names the commands"

# --version: the short path (the flag alone) prints what the parser prints for it, the same
# version the result file records, as one line; a failed write of it is exit 3.
expect_exit 0 "--version" -- "$exe" --version
cp out.txt version.txt
expect_exit 0 "--version through the parser" -- "$exe" --version schema
cmp -s version.txt out.txt && ok "--version alone = through the parser" || { bad "--version differs"; cat version.txt out.txt; }
[[ $(wc -l <version.txt) -eq 1 ]] && grep -qE '^[0-9]+\.[0-9]+\.[0-9]+' version.txt \
  && ok "--version: one line, a version number" || { bad "--version line"; cat version.txt; }
recorded=$(/usr/bin/python3 -c 'import h5py, sys; v = h5py.File(sys.argv[1]).attrs["version"]; print(v.decode() if isinstance(v, bytes) else v)' out.h5)
[[ $recorded == "$(cat version.txt)" ]] && ok "--version = the result file's version" \
  || bad "--version '$(cat version.txt)' vs the file's '$recorded'"
"$exe" --version >/dev/full 2>err.txt; rc=$?
[[ $rc -eq 3 ]] && grep -q "cannot write to standard output" err.txt && ok "--version > /dev/full: exit 3, said" \
  || { bad "--version > /dev/full: exit $rc"; cat err.txt; }

# The summary table: step time mean, p50, p99, max; the failure column is solve_fail.
expect_exit 0 "run with all four controllers" -- "$exe" run "$src/scenarios/paper_turn.yaml" -o four.h5 \
  --set duration=10 --controllers smpc,mmpc,ampc,nmpc
expect_grep out.txt "step_mean_us step_p50_us step_p99_us step_max_us solve_fail" "summary table columns"
grep -q "qp_fail" out.txt && bad "the table still says qp_fail" || ok "no qp_fail column"

# --set into lists: the item's value changes, the others stay; a bad index is exit 2 naming it.
expect_exit 0 "--set leader.path[1].turn_rate" -- "$exe" check "$src/scenarios/paper_turn.yaml" \
  --set 'leader.path[1].turn_rate=0.02'
expect_grep out.txt "    - {duration: 100, turn_rate: 0.02}" "path[1] set"
expect_grep out.txt "    - {duration: 20, turn_rate: 0}" "path[0] kept"
expect_exit 0 "--set followers[2].target" -- "$exe" check "$src/scenarios/reconfigure_vee.yaml" \
  --set 'followers[2].target=[-40,20]'
/usr/bin/python3 - out.txt <<'PY' && ok "followers[2].target set, f1 kept" || bad "followers[2].target"
import sys, yaml
d = yaml.safe_load(open(sys.argv[1]))
f = d["followers"]
sys.exit(0 if f[2]["target"] == [-40, 20] and f[0]["target"] == [-40, 30] else 1)
PY
expect_exit 2 "--set index out of range" -- "$exe" run "$src/scenarios/paper_turn.yaml" -o bad.h5 \
  --set 'leader.path[3].turn_rate=0.02'
expect_grep err.txt "leader.path[3]: expected an index below 3 (leader.path has 3 items), found [3]" "out of range named"
[ ! -e bad.h5 ] && ok "nothing written" || bad "bad.h5 written"

# Settling needs metrics.settle_hold inside the band before the end (noise-free paper_turn enters it at 28.8 s).
for hold in 0 5; do
  "$exe" run "$src/scenarios/paper_turn.yaml" -o hold$hold.h5 --quiet --controllers smpc \
    --set duration=32 --set metrics.settle_hold=$hold --set sensors.leader_position_noise=0
done
/usr/bin/python3 - hold0.h5 hold5.h5 <<'PY' && ok "settle_hold 0: 28.8 s; 5: not settled (3.2 s in the band)" || bad "settle_hold"
import sys, math, h5py
a = h5py.File(sys.argv[1])["smpc"].attrs["settle_time_s"]
b = h5py.File(sys.argv[2])["smpc"].attrs["settle_time_s"]
print("settle_time_s with hold 0:", a, "hold 5:", b)
sys.exit(0 if abs(a - 28.8) < 1e-9 and math.isnan(b) else 1)
PY

# Warnings: a valid set-up that cannot hold the formation; the exit code is unchanged.
expect_exit 0 "a speed band without the leader's speed warns" -- "$exe" run "$src/scenarios/paper_turn.yaml" \
  -o warn.h5 --quiet --controllers smpc --set duration=2 --set 'limits.speed=[41,45]' --set follower.speed=42
expect_grep err.txt "warning: --set limits.speed=[41,45]: limits.speed [41, 45] m/s does not include the leader's speed 40 m/s (leader.speed)" "speed warning"
[ -e warn.h5 ] && ok "the run still writes its result" || bad "no warn.h5"
expect_exit 0 "check warns too" -- "$exe" check "$src/scenarios/paper_turn.yaml" --set 'limits.turn_rate=[-0.01,0.01]'
expect_grep err.txt "does not include the leader's turn rate 0.015707963267948967 rad/s (leader.path[1].turn_rate)" "turn-rate warning"
expect_exit 0 "a paper scenario gives no warning" -- "$exe" check "$src/scenarios/paper_straight.yaml"
[ ! -s err.txt ] && ok "no warning for paper_straight" || { bad "unexpected stderr"; cat err.txt; }

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
