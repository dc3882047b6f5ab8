#!/usr/bin/env bash
# Faults during a run, end to end through the formation-sim executable:
#   faults_test.sh FORMATION_SIM SOURCE_DIR
# QP failures (iteration limit 1 via --set, injected infeasible steps), a non-finite command,
# SIGINT/SIGTERM mid-run, an interrupted overwrite, an unwritable folder, a full disk.
# The fault hooks FORMATION_FAULT_* are test-only (src/sim/closed_loop.cpp), not scenario keys.
# Prints "N passed, M failed"; exits 1 on any failure.
set -u
exe=$1
src=$2
check=(/usr/bin/python3 "$src/tests/reliability/check_reliability.py")
work=$(mktemp -d "${TMPDIR:-/tmp}/formation_faults.XXXXXX") || exit 2
mounted=""
cleanup() {
  [[ -n "$mounted" ]] && umount "$mounted" 2>/dev/null
  rm -rf -- "$work"
}
trap cleanup EXIT
cd "$work" || exit 2
tmp=$work
# shellcheck source=../cli_checks.sh
source "$src/tests/cli_checks.sh"  # passed / failed, ok, bad
# expect_rc NAME WANT RC
expect_rc() { if [[ $3 -eq $2 ]]; then ok "$1: exit $3"; else bad "$1: exit $3, expected $2"; cat err 2>/dev/null | head -5; fi; }
# only_files DIR NAME...: the folder holds exactly these files (no temporary file left)
only_files() {
  local dir=$1; shift
  local have want
  have=$(cd "$dir" && find . -mindepth 1 -printf '%P\n' | sort | tr '\n' ' ')
  want=$(printf '%s\n' "$@" | sed '/^$/d' | sort | tr '\n' ' ')
  if [[ "$have" == "$want" ]]; then ok "$dir holds exactly: ${want:-nothing}"; else bad "$dir holds '$have', expected '$want'"; fi
}
# run_then_signal SIGNAL OUT ARGS...: starts a long run, sends SIGNAL after ${delay_s:-1} s,
# returns its code
run_then_signal() {
  local sig=$1 out=$2; shift 2
  # Horizon 60 makes a step slow enough (tens of microseconds) that the signal lands mid-run.
  "$exe" run "$src/scenarios/paper_turn.yaml" -o "$out" --set duration=100000 --set mpc.horizon=60 "$@" \
      >out.txt 2>err </dev/null &
  local pid=$!
  sleep "${delay_s:-1}"
  kill -s "$sig" "$pid"
  wait "$pid"
}
turn="$src/scenarios/paper_turn.yaml"
# The same, retried with longer waits until the signal lands inside the first controller's loop
# (on a loaded machine one second may not get past loading and allocating): returns the run's
# exit code. Every try writes the same output path.
signal_mid_run() {
  local sig=$1 out=$2 rc=0 n=0; shift 2
  for delay_s in 1 2 4 8 16; do
    run_then_signal "$sig" "$out" "$@"
    rc=$?
    n=$("${check[@]}" samples "${out%.h5}.partial.h5" smpc 2>/dev/null)
    [[ "$n" =~ ^[0-9]+$ && $n -gt 1 ]] && break
  done
  unset delay_s
  return "$rc"
}

# 1. Iteration limit 1: the controller's fallback on a failed QP; statuses recorded and counted;
#    exit 0.
mkdir d1
"$exe" run "$turn" -o d1/it1.h5 --quiet --set mpc.qp_max_iterations=1 2>err
expect_rc "qp_max_iterations=1" 0 $?
for c in smpc mmpc; do
  if "${check[@]}" qp_failures d1/it1.h5 $c; then ok "iteration limit 1: $c failures counted"; else bad "iteration limit 1: $c"; fi
done
if /usr/bin/python3 -c "
import h5py, sys, numpy as np
s = h5py.File('d1/it1.h5')['smpc/solver/status'][()]
sys.exit(0 if np.count_nonzero(s == 2) > 0 else 1)"; then ok "iteration limit 1: status 2 (iteration_limit) recorded"; else bad "no step hit the iteration limit"; fi

# 2. Injected infeasible QP at steps 3, 4, 5 (both controllers), exit 0; steps before equal a
#    clean run's, the failed ones hold the fallback.
"$exe" run "$turn" -o d1/clean.h5 --quiet 2>err
expect_rc "clean run" 0 $?
FORMATION_FAULT_QP_INFEASIBLE_STEPS=3,4,5 "$exe" run "$turn" -o d1/infeasible.h5 --quiet 2>err
expect_rc "infeasible steps 3,4,5" 0 $?
for c in smpc mmpc; do
  if "${check[@]}" qp_failures d1/infeasible.h5 $c 3,4,5; then ok "infeasible: $c statuses 1 at 3,4,5"; else bad "infeasible: $c"; fi
done
if /usr/bin/python3 -c "
import h5py, sys, numpy as np
a, b = h5py.File('d1/clean.h5'), h5py.File('d1/infeasible.h5')
for c in ('smpc', 'mmpc'):
    va, vb = a[c + '/command/speed'][()], b[c + '/command/speed'][()]
    assert np.array_equal(va[:3], vb[:3]), 'steps 0-2 differ'
    assert np.count_nonzero(a[c + '/solver/status'][()]) == 0, 'clean run has failures'
sys.exit(0)"; then ok "infeasible: steps before the fault equal the clean run"; else bad "infeasible: prefix"; fi

# 3. A non-finite command at mmpc step 50: mmpc stops with 51 samples, smpc unaffected, exit 3.
FORMATION_FAULT_NONFINITE_STEP=mmpc:50 "$exe" run "$turn" -o d1/nonfinite.h5 --quiet 2>err
expect_rc "non-finite command" 3 $?
if grep -q "controller mmpc stopped early: non-finite command at step 50" err; then ok "non-finite: message"; else bad "non-finite: message: $(cat err)"; fi
if "${check[@]}" stopped d1/nonfinite.h5 mmpc 51 "non-finite command at step 50"; then ok "non-finite: mmpc group kept"; else bad "non-finite: mmpc group"; fi
if "${check[@]}" completed d1/nonfinite.h5 smpc && "${check[@]}" same_group d1/nonfinite.h5 smpc d1/clean.h5 smpc; then
  ok "non-finite: smpc ran in full, equal to the clean run"; else bad "non-finite: smpc"; fi
if "${check[@]}" prefix d1/nonfinite.h5 mmpc d1/clean.h5; then ok "non-finite: mmpc holds what it had"; else bad "non-finite: mmpc prefix"; fi
only_files d1 it1.h5 clean.h5 infeasible.h5 nonfinite.h5

# 3b. A failing controller in a formation. NMPC's command turns NaN at step 50 for every
# follower; those runs stop there, SMPC's formation completes, and the file has everything.
mkdir d2
FORMATION_FAULT_NONFINITE_STEP=nmpc:50 "$exe" run "$src/scenarios/reconfigure_vee.yaml" -o d2/vee.h5 \
  --controllers smpc,nmpc --quiet 2>err
expect_rc "formation: non-finite command" 3 $?
if grep -q "controller nmpc (follower f3) stopped early: non-finite command at step 50" err; then
  ok "formation: message names the follower"; else bad "formation: message: $(cat err)"; fi
if "${check[@]}" stopped d2/vee.h5 nmpc/f3 51 "non-finite command at step 50"; then
  ok "formation: nmpc/f3 kept with 51 samples"; else bad "formation: nmpc/f3"; fi
all_smpc=1
for f in f1 f2 f3 f4; do "${check[@]}" completed d2/vee.h5 "smpc/$f" >/dev/null || all_smpc=0; done
[ "$all_smpc" -eq 1 ] && "${check[@]}" completed d2/vee.h5 smpc >/dev/null \
  && ok "formation: every smpc run completed" || bad "formation: smpc runs"
if /usr/bin/python3 -c 'import h5py, sys; g = h5py.File(sys.argv[1])["nmpc"]; sys.exit(int(g.attrs["completed"]) != 0 or g["time"].shape[0] != 51)' d2/vee.h5; then
  ok "formation: nmpc group completed = 0, separations over the 51 common samples"; else bad "formation: nmpc group"; fi
only_files d2 vee.h5

# 4. SIGTERM and SIGINT mid-run: results so far written to out.partial.h5 (said on stderr), exit
#    143 / 130, no temporary file.
for sig in TERM INT; do
  mkdir "s$sig"
  signal_mid_run "$sig" "s$sig/out.h5"
  rc=$?
  want=$([[ $sig == TERM ]] && echo 143 || echo 130)
  expect_rc "SIG$sig mid-run" "$want" "$rc"
  if grep -q "interrupted by SIG$sig: writing the results so far to s$sig/out.partial.h5" err; then
    ok "SIG$sig: message"; else bad "SIG$sig: message: $(cat err)"; fi
  only_files "s$sig" out.partial.h5
  if "${check[@]}" stopped "s$sig/out.partial.h5" smpc any interrupted &&
     "${check[@]}" stopped "s$sig/out.partial.h5" mmpc 1 "not run: interrupted before it started"; then
    ok "SIG$sig: completed = 0, statuses"; else bad "SIG$sig: groups"; fi
done
# What the interrupted smpc holds equals a clean run of exactly that length (SMPC does not depend
# on the duration; the noise draws are per sample). On a loaded machine the first second may not
# reach step 1: wait longer until the interrupted run has steps.
n=1
for delay_s in 2 4 8 16; do
  rm -rf sLONG && mkdir sLONG
  run_then_signal TERM sLONG/out.h5 --controllers smpc
  n=$("${check[@]}" samples sLONG/out.partial.h5 smpc)
  [[ "$n" =~ ^[0-9]+$ && $n -gt 1 ]] && break
done
unset delay_s
if [[ "$n" =~ ^[0-9]+$ && $n -gt 1 ]]; then
  dur=$(/usr/bin/python3 -c "print(repr(($n - 1) * 0.2))")
  "$exe" run "$turn" -o d1/short.h5 --quiet --controllers smpc --set mpc.horizon=60 \
      --set duration="$dur" 2>err
  expect_rc "clean run of the interrupted length ($n samples)" 0 $?
  if "${check[@]}" prefix sLONG/out.partial.h5 smpc d1/short.h5; then ok "SIGTERM: results so far ($n samples) equal a clean run"; else bad "SIGTERM: prefix"; fi
else
  bad "SIGTERM: the interrupted run never got past sample 0 ($n)"
fi

# 5. Interrupting a run that targets an existing result: SIGKILL leaves the old file intact;
#    SIGTERM leaves it intact too and writes the results so far to result.partial.h5.
mkdir ow
cp d1/clean.h5 ow/result.h5
run_then_signal KILL ow/result.h5
if cmp -s d1/clean.h5 ow/result.h5; then ok "SIGKILL: the old file is intact"; else bad "SIGKILL: the old file changed"; fi
only_files ow result.h5
signal_mid_run TERM ow/result.h5
expect_rc "SIGTERM on an existing file" 143 $?
if cmp -s d1/clean.h5 ow/result.h5; then ok "SIGTERM: the complete old file is intact"; else bad "SIGTERM: the old file changed"; fi
if "${check[@]}" stopped ow/result.partial.h5 smpc any interrupted; then ok "SIGTERM: partial result beside it"; else bad "SIGTERM: partial result"; fi
only_files ow result.h5 result.partial.h5

# 5b. A signal during the final write (injected at its start): the complete result is written
#     where it was going, equal to a clean run, and the run still exits as interrupted.
for sig in INT TERM; do
  mkdir "late$sig"
  want=143; [[ $sig == INT ]] && want=130
  FORMATION_FAULT_SIGNAL_DURING_WRITE=$sig "$exe" run "$turn" -o "late$sig/out.h5" --quiet 2>err
  expect_rc "SIG$sig during the final write" $want $?
  if grep -q "interrupted by SIG$sig while writing" err; then ok "SIG$sig while writing: said on stderr"; else bad "SIG$sig while writing: stderr: $(cat err)"; fi
  if "${check[@]}" completed "late$sig/out.h5" smpc && "${check[@]}" completed "late$sig/out.h5" mmpc &&
     "${check[@]}" same_group "late$sig/out.h5" smpc d1/clean.h5 smpc &&
     "${check[@]}" same_group "late$sig/out.h5" mmpc d1/clean.h5 mmpc; then
    ok "SIG$sig while writing: the complete result, equal to a clean run"
  else bad "SIG$sig while writing: result"; fi
  only_files "late$sig" out.h5
done

# 6. Output folder missing or unwritable: exit 3 before the simulation, nothing left.
"$exe" run "$turn" -o missing/out.h5 --quiet 2>err
expect_rc "missing output folder" 3 $?
if grep -q "missing" err; then ok "missing folder: message names it: $(head -1 err)"; else bad "missing folder: $(cat err)"; fi
nobody=(setpriv --reuid=65534 --regid=65534 --clear-groups)
if [[ $(id -u) -eq 0 ]] && command -v setpriv >/dev/null && "${nobody[@]}" test -x "$exe"; then
  mkdir locked && chmod 755 locked
  chmod 755 "$work"
  # The other user may not be able to read the checkout (a clone in a private temp folder):
  # give it the resolved scenario, which is self-contained, in the work folder.
  "$exe" check "$turn" >"$work/turn_resolved.yaml"
  chmod 644 "$work/turn_resolved.yaml"
  "${nobody[@]}" "$exe" run "$work/turn_resolved.yaml" \
      -o "$work/locked/out.h5" --quiet >/dev/null 2>err
  expect_rc "unwritable folder (as uid 65534)" 3 $?
  if grep -q "locked" err; then ok "unwritable: message: $(head -1 err)"; else bad "unwritable: $(cat err)"; fi
  only_files locked
else
  echo "skip unwritable folder: needs root, setpriv, and an executable another user can run"
fi

# 7. A full disk (a 64 KiB tmpfs; the result is larger): exit 3 after the simulation, nothing left.
if [[ $(id -u) -eq 0 ]] && mkdir full && mount -t tmpfs -o size=64k tmpfs full 2>/dev/null; then
  mounted="$work/full"
  "$exe" run "$turn" -o full/out.h5 --quiet 2>err
  expect_rc "full disk" 3 $?
  echo "     message: $(head -1 err)"
  only_files full
  umount full && mounted=""
else
  echo "skip full disk: cannot mount a tmpfs here"
fi

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
