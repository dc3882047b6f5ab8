#!/usr/bin/env bash
# Same scenario + same seed = byte-identical data, read back with h5py:
#   determinism_test.sh FORMATION_SIM SOURCE_DIR
# Two full runs of the noisy paper scenario (the same command) agree on every dataset and
# attribute except created_utc and the timing figures, for all four controllers (NMPC's SLSQP included); the smpc
# (mmpc, nmpc) group of a `--controllers smpc` (mmpc, nmpc) run equals that of the full run; and a
# different seed does differ (the comparison can fail).
set -u
exe=$1
src=$2
check=(/usr/bin/python3 "$src/tests/reliability/check_reliability.py")
work=$(mktemp -d "${TMPDIR:-/tmp}/formation_determinism.XXXXXX") || exit 2
trap 'rm -rf -- "$work"' EXIT
cd "$work" || exit 2
tmp=$work
# shellcheck source=../cli_checks.sh
source "$src/tests/cli_checks.sh"  # passed / failed, ok, bad
turn="$src/scenarios/paper_turn.yaml"

all=smpc,mmpc,ampc,nmpc
# The same command twice, in two folders: the command line (a root attribute) is part of the
# input, so it is the same too and every root attribute but created_utc must agree.
for run in a b; do
  mkdir -p $run && (cd $run && "$exe" run "$turn" -o full.h5 --quiet --controllers $all) || bad "run $run failed"
  cp $run/full.h5 $run.h5
done
"$exe" run "$turn" -o smpc.h5 --quiet --controllers smpc || bad "smpc-only run failed"
"$exe" run "$turn" -o mmpc.h5 --quiet --controllers mmpc || bad "mmpc-only run failed"
"$exe" run "$turn" -o nmpc.h5 --quiet --controllers nmpc || bad "nmpc-only run failed"
"$exe" run "$turn" -o seed2.h5 --quiet --set seed=2 --controllers $all || bad "seed 2 run failed"

if "${check[@]}" same_root a.h5 b.h5; then ok "two runs: root attributes"; else bad "two runs: root attributes"; fi
for c in smpc mmpc ampc nmpc; do
  if "${check[@]}" same_group a.h5 $c b.h5 $c; then ok "two runs: $c"; else bad "two runs: $c"; fi
  if "${check[@]}" same_group a.h5 $c seed2.h5 $c >/dev/null; then bad "seed 2 gives the same $c data"; else ok "seed 2 differs ($c)"; fi
  [[ -e $c.h5 ]] || continue
  if "${check[@]}" same_group a.h5 $c $c.h5 $c; then ok "--controllers $c equals the full run's $c"; else bad "--controllers $c"; fi
done
echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
