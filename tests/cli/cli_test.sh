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
grep -q "expected one of smpc, mmpc, ampc, nmpc, found 'foo'" err.txt && ok "controller message" || bad "controller message"

# 5. --summary-csv appends rows; the header is written once.
"$exe" run "$src/scenarios/paper_straight.yaml" -o s1.h5 --quiet --summary-csv sweep.csv --set mpc.e_max=2
"$exe" run "$src/scenarios/paper_straight.yaml" -o s2.h5 --quiet --summary-csv sweep.csv --set mpc.e_max=10
lines=$(wc -l <sweep.csv)
[ "$lines" -eq 5 ] && ok "summary csv has header + 4 rows" || { bad "summary csv has $lines lines"; cat sweep.csv; }
head -1 sweep.csv | grep -q "^scenario,controller,mpc.e_max,completed,settle_time_s" && ok "csv header" || { bad "csv header"; head -1 sweep.csv; }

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

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
