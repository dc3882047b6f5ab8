#!/usr/bin/env bash
# Monte Carlo under hostile use, end to end (docs/testing.md, "Hostile input"; docs/monte-carlo.md):
#   monte_carlo_test.sh FORMATION_SIM SOURCE_DIR
# 1. seeds: uint64 end to end, stored exactly (2^53 + 1, 2^64 - 1 read back with h5py as
#    integers), run 0 at seed 2^64 - 1 equal to the single run of that seed, seed + i past
#    2^64 - 1 refused, bad --first-seed text an input error (exit 2) before any flight;
# 2. an interrupted Monte Carlo never replaces a complete file: NAME.partial.h5 beside it;
# 3. memory: a --runs whose summaries alone pass 4 GiB refused at once with the estimate, and
#    long flights on several jobs refused though each passes the single-run limit;
# 4. a huge --jobs runs on at most the cores, the file as with --jobs 1; a thread the system
#    refuses (RLIMIT_NPROC, root only) leaves its runs to the others;
# 5. vary: seed refused, a key and its _deg twin refused, check as strict as run;
# 6. hostile /monte_carlo groups (hostile_mc_h5.py): compare, compare --expect and diff exit 2
#    naming the dataset or attribute;
# 7. diff compares the /monte_carlo arrays, statistics and seeds (exactly); the statistics
#    attributes are written and agree with numpy on the file's own arrays;
# 8. a full disk under --summary-csv (a small tmpfs, root only; skipped otherwise): exit 3, the
#    CSV byte for byte as before.
# Prints "N passed, M failed"; exits 1 on any failure.
set -u
exe=$1
src=$2
py=/usr/bin/python3
work=$(mktemp -d "${TMPDIR:-/tmp}/formation_mc_reliability.XXXXXX") || exit 2
mnt=""
cleanup() {
  [[ -n $mnt ]] && umount "$mnt" 2>/dev/null
  rm -rf -- "$work"
}
trap cleanup EXIT
cd "$work" || exit 2
tmp=$work
# shellcheck source=../cli_checks.sh
source "$src/tests/cli_checks.sh"  # passed / failed, ok, bad, expect_exit, expect_grep
"$exe" check "$src/scenarios/paper_turn.yaml" --set duration=4 >s.yaml || exit 2
# Noise-free: every run flies the same, whatever its seed (for the exact-seed diff below).
"$exe" check "$src/scenarios/paper_turn.yaml" --set duration=4 \
  --set sensors.leader_position_noise=0 >quiet.yaml || exit 2
mc=(timeout 120 "$exe" run s.yaml --quiet)
no_file() { if [[ ! -e $1 ]]; then ok "$2: nothing written"; else bad "$2: $1 written"; fi; }

# 1. Seeds.
expect_exit 0 "seed 2^53 + 1" -- "${mc[@]}" --runs 3 --first-seed 9007199254740993 -o big53.h5
expect_exit 0 "seed 2^64 - 1" -- "${mc[@]}" --runs 1 --first-seed 18446744073709551615 -o max64.h5
expect_exit 0 "seeds read back exactly" -- "$py" -c "
import h5py, numpy as np
for path, first, n in (('big53.h5', 2**53 + 1, 3), ('max64.h5', 2**64 - 1, 1)):
    with h5py.File(path, 'r') as f:
        mc = f['monte_carlo']
        assert mc['seed'].dtype == np.uint64, mc['seed'].dtype
        seeds = [int(s) for s in mc['seed'][()]]
        assert seeds == [first + i for i in range(n)], (path, seeds)
        assert mc.attrs['first_seed'].dtype == np.uint64 and int(mc.attrs['first_seed']) == first
        assert int(f.attrs['seed']) == first, f.attrs['seed']"
expect_exit 0 "single run at seed 2^64 - 1" -- timeout 60 "$exe" run s.yaml --quiet \
  --set seed=18446744073709551615 -o single64.h5
expect_exit 0 "run 0 at seed 2^64 - 1 is the single run" -- "$exe" diff --rtol 0 --atol 0 \
  single64.h5 max64.h5
expect_exit 2 "seed + 1 past 2^64 - 1" -- "${mc[@]}" --runs 2 --first-seed 18446744073709551615 -o wrap.h5
expect_grep err.txt "--first-seed: expected a first seed of at most 2^64 - 1 - (runs - 1) = 18446744073709551614 for 2 runs" "seed + i: said with the limit"
no_file wrap.h5 "seed + i"
printf 'include: s.yaml\nseed: 18446744073709551615\nmonte_carlo: {runs: 3}\n' >wrap.yaml
expect_exit 2 "scenario seed + i past 2^64 - 1 (check)" -- "$exe" check wrap.yaml
expect_grep err.txt "wrap.yaml:2:1: seed: expected a first seed of at most" "check: seed located"
expect_exit 2 "scenario seed + i past 2^64 - 1 (run)" -- "$exe" run wrap.yaml -o wrap.h5 --quiet
no_file wrap.h5 "scenario seed + i"
for text in -1 18446744073709551616 99999999999999999999999 1e5 ' 7' 0x10 ''; do
  expect_exit 2 "--first-seed '$text'" -- "${mc[@]}" --runs 2 --first-seed "$text" -o bad_seed.h5
  expect_grep err.txt "formation-sim: --first-seed: expected an integer in [0, 18446744073709551615], found '$text'" "--first-seed '$text': said"
done
no_file bad_seed.h5 "--first-seed text"

# 2. An interrupted Monte Carlo over a complete file.
expect_exit 0 "a complete result" -- "${mc[@]}" --runs 2 -o done.h5
before=$(sha256sum done.h5)
interrupt() {  # interrupt SIGNAL OUTPUT: a long Monte Carlo, stopped after 2 s
  timeout 120 "$exe" run s.yaml --quiet --runs 100000 --jobs 2 -o "$2" 2>"int_$1.txt" &
  local pid=$!
  sleep 2
  kill "-$1" "$pid"
  wait "$pid"
}
interrupt TERM done.h5; rc=$?
[[ $rc -eq 143 ]] && ok "SIGTERM over a complete file: exit 143" || bad "SIGTERM: exit $rc"
[[ $(sha256sum done.h5) == "$before" ]] && ok "the complete file is untouched" || bad "done.h5 replaced"
expect_grep int_TERM.txt "runs completed to done.partial.h5" "said where the partial result went"
expect_exit 0 "the partial result beside it, marked" -- "$py" -c "
import h5py
with h5py.File('done.partial.h5', 'r') as f:
    mc = f['monte_carlo']
    n = int(mc.attrs['runs_completed'])
    assert mc.attrs['completed'] == 0 and 0 <= n < 100000, n
    assert mc.attrs['status_text'].startswith('interrupted'), mc.attrs['status_text']
    assert len(mc['seed']) == n == f.attrs['monte_carlo_runs']"
interrupt INT new.h5; rc=$?
[[ $rc -eq 130 ]] && ok "SIGINT, new output: exit 130" || bad "SIGINT new: exit $rc"
no_file new.h5 "SIGINT, new output"
[[ -f new.partial.h5 ]] && ok "SIGINT, new output: new.partial.h5" || bad "no new.partial.h5"
expect_exit 0 "compare reads the partial file" -- "$exe" compare new.partial.h5
# A signal while a million runs are still drawn (about 50 us each): nothing flies, the file
# says 0 runs completed, beside the output.
printf 'include: s.yaml\nmonte_carlo:\n  vary:\n    follower.relative: {uniform: [[-110, -110], [-90, -90]]}\n' >drawn.yaml
timeout 120 "$exe" run drawn.yaml --quiet --runs 1000000 -o drawn.h5 2>int_drawn.txt &
pid=$!
sleep 1
kill -TERM "$pid"
wait "$pid"; rc=$?
[[ $rc -eq 143 ]] && ok "SIGTERM while drawing: exit 143" || bad "SIGTERM while drawing: exit $rc"
no_file drawn.h5 "SIGTERM while drawing"
expect_exit 0 "SIGTERM while drawing: 0 runs, marked" -- "$py" -c "
import h5py
with h5py.File('drawn.partial.h5', 'r') as f:
    mc = f['monte_carlo']
    assert mc.attrs['completed'] == 0 and mc.attrs['runs_completed'] == 0
    assert mc.attrs['runs_requested'] == 1000000 and len(mc['seed']) == 0"
# compare on it: no verdict drawn from nothing.
expect_exit 0 "compare, 0 runs" -- "$exe" compare drawn.partial.h5
expect_grep out.txt "verdict (mmpc vs smpc): inconclusive (no run with both MMPC's and SMPC's IAE finite" \
  "compare, 0 runs: nothing to test"

# 3. Memory bounded for the run as a whole.
SECONDS=0
expect_exit 2 "--runs 10^7, four controllers" -- timeout 60 "$exe" run s.yaml --quiet \
  --runs 10000000 --controllers smpc,mmpc,ampc,nmpc -o mem.h5
expect_grep err.txt "--runs: expected a Monte Carlo run of at most 4 GiB estimated memory, found about" "--runs 10^7: the limit"
expect_grep err.txt "10000000 runs x 1681 bytes of summaries" "--runs 10^7: the estimate's parts"
((SECONDS < 20)) && ok "--runs 10^7: refused in ${SECONDS} s" || bad "--runs 10^7: took ${SECONDS} s"
no_file mem.h5 "--runs 10^7"
# With vary: refused before the ten million draws, not after them.
SECONDS=0
expect_exit 2 "--runs 10^7 with vary" -- timeout 60 "$exe" run drawn.yaml --quiet \
  --runs 10000000 --controllers smpc,mmpc,ampc,nmpc -o mem.h5
expect_grep err.txt "10000000 runs x 1729 bytes of summaries" "--runs 10^7 with vary: the drawn values counted"
((SECONDS < 20)) && ok "--runs 10^7 with vary: refused in ${SECONDS} s" || bad "--runs 10^7 with vary: took ${SECONDS} s"
printf 'include: s.yaml\ncontrollers: [smpc, mmpc, ampc, nmpc]\nmonte_carlo: {runs: 10000000}\n' >mem.yaml
expect_exit 2 "monte_carlo.runs 10^7 (check)" -- timeout 60 "$exe" check mem.yaml
expect_grep err.txt "mem.yaml:3:15: monte_carlo.runs: expected a Monte Carlo run of at most 4 GiB" "check: located"
# One flight passes the single-run limit (4 copies of 0.75 GiB); run 0 in full plus the jobs'
# flights (2 copies each) do not.
long=(--set duration=60000 --set dt=0.1 --set 'controllers=[smpc, mmpc, ampc, nmpc]')
expect_exit 2 "long flights x jobs" -- timeout 60 "$exe" run s.yaml --quiet "${long[@]}" \
  --runs 4 --jobs 2 -o long.h5
expect_grep err.txt "per flight" "long flights x jobs: the estimate's parts"
expect_exit 0 "the same flight alone passes the single-run check" -- timeout 60 "$exe" check \
  s.yaml "${long[@]}"

# 4. A huge --jobs.
expect_exit 0 "--jobs 10^6" -- "${mc[@]}" --runs 3 --jobs 1000000 -o jobs_huge.h5
expect_grep err.txt "formation-sim: --jobs 1000000: using" "--jobs 10^6: the threads used said"
expect_exit 0 "--jobs 1" -- "${mc[@]}" --runs 3 --jobs 1 -o jobs_1.h5
expect_exit 0 "--jobs 10^6 writes what --jobs 1 writes" -- "$exe" diff --rtol 0 --atol 0 \
  jobs_1.h5 jobs_huge.h5
expect_grep out.txt "monte_carlo: equal" "diff looked at /monte_carlo"

# A thread the system refuses (root only: another user with at most 1 process): the runs go on
# the threads that started, said on stderr, the file as with --jobs 1. In the sanitizer build
# LeakSanitizer's exit-time check needs a thread of its own, which that limit refuses too, so it
# is off for this one process (ASan's other checks stay on).
if [[ $(id -u) -eq 0 && $(nproc) -ge 2 ]] && command -v setpriv >/dev/null && command -v prlimit >/dev/null; then
  mkdir nobody && chmod 711 "$work" && chmod 777 nobody && cp s.yaml nobody/
  expect_exit 0 "a thread refused" -- env ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
    setpriv --reuid 65534 --regid 65534 --clear-groups \
    timeout 60 prlimit --nproc=1 "$exe" run nobody/s.yaml --quiet --runs 3 --jobs 2 -o nobody/one.h5
  expect_grep err.txt "formation-sim: --jobs: only 1 of 2 threads could start" "a thread refused: said"
  expect_exit 0 "a thread refused: the file as with --jobs 1" -- "$exe" diff --rtol 0 --atol 0 \
    jobs_1.h5 nobody/one.h5
else
  echo "skipped: a thread refused (needs root, 2 cores, setpriv and prlimit)"
fi

# 5. vary: what cannot vary, twins, and check as strict as run.
vary() {  # vary NAME KEY: DIST...: a scenario with that vary block
  local name=$1; shift
  { printf 'include: s.yaml\nmonte_carlo:\n  runs: 3\n  vary:\n'
    for line in "$@"; do printf '    %s\n' "$line"; done; } >"$name.yaml"
}
vary seed 'seed: {choice: [1, 2]}'
vary twin 'follower.heading: {normal: [0, 0.1]}' 'follower.heading_deg: {normal: [0, 5]}'
vary index '"leader.path[1].turn_rate": {uniform: [0.01, 0.02]}' '"leader.path[01].turn_rate": {uniform: [0.01, 0.02]}'
vary far '"leader.path[7].turn_rate": {uniform: [0.01, 0.02]}'
for case in "seed|seed.yaml:5:11: monte_carlo.vary.seed: expected a key other than seed, found \"seed\"" \
            "twin|twin.yaml:6:27: monte_carlo.vary.follower.heading_deg: expected each value varied once (\"follower.heading\" varies the same value)" \
            "index|monte_carlo.vary.leader.path[01].turn_rate: expected each value varied once" \
            "far|monte_carlo run 0: vary leader.path[7].turn_rate drew"; do
  name=${case%%|*} message=${case#*|}
  expect_exit 2 "vary $name refused by check" -- "$exe" check "$name.yaml"
  expect_grep err.txt "$message" "vary $name: check's message"
  cp err.txt "check_$name.txt"
  expect_exit 2 "vary $name refused by run" -- "$exe" run "$name.yaml" -o "$name.h5" --quiet
  if cmp -s err.txt "check_$name.txt"; then ok "vary $name: run and check say the same"
  else bad "vary $name: run says $(cat err.txt)"; fi
  no_file "$name.h5" "vary $name"
done

# 6. Hostile /monte_carlo groups.
vary good 'follower.relative: {uniform: [[-110, -110], [-90, -90]]}'
expect_exit 0 "a good Monte Carlo file" -- "$exe" run good.yaml -o good.h5 --quiet
mkdir h5
"$py" "$src/tests/reliability/hostile_mc_h5.py" good.h5 h5 >cases.txt || exit 2
while read -r name where; do
  for cmd in "compare h5/$name.h5" "compare h5/$name.h5 --expect no-worse" \
             "diff good.h5 h5/$name.h5" "diff h5/$name.h5 good.h5"; do
    read -r -a words <<<"$cmd"
    timeout 20 "$exe" "${words[@]}" >out.txt 2>err.txt; rc=$?
    if [[ $rc -eq 2 ]] && grep -qF -- "$where" err.txt; then ok "$cmd: exit 2 naming $where"
    else bad "$cmd: exit $rc (expected 2 naming $where): $(head -c 300 err.txt)"; fi
  done
done <cases.txt
[[ $(wc -l <cases.txt) -ge 20 ]] && ok "$(wc -l <cases.txt) hostile cases" || bad "too few cases"

# 7. diff on /monte_carlo; the statistics attributes.
expect_exit 0 "the statistics attributes agree with numpy" -- "$py" -c "
import h5py, numpy as np
with h5py.File('good.h5', 'r') as f:
    mc = f['monte_carlo']
    d = mc['mmpc/iae_m_s'][()] - mc['smpc/iae_m_s'][()]
    a = mc.attrs
    assert abs(a['iae_diff_mean_m_s'] - d.mean()) <= 1e-12 * abs(d.mean()), (a['iae_diff_mean_m_s'], d.mean())
    assert a['iae_diff_ci95_lo_m_s'] <= a['iae_diff_mean_m_s'] <= a['iae_diff_ci95_hi_m_s']
    assert 0 <= a['iae_p_value'] <= 1"
cp good.h5 changed_value.h5 && cp good.h5 changed_stat.h5
"$py" -c "
import h5py
with h5py.File('changed_value.h5', 'r+') as f:
    v = f['monte_carlo/smpc/iae_m_s']; x = v[()]; x[1] *= 1.001; v[...] = x
with h5py.File('changed_stat.h5', 'r+') as f:
    f['monte_carlo'].attrs['iae_p_value'] = 0.5 * f['monte_carlo'].attrs['iae_p_value'] + 0.25" || exit 2
expect_exit 1 "diff: a per-run value" -- "$exe" diff good.h5 changed_value.h5
expect_grep out.txt "monte_carlo: 1 of" "diff: the Monte Carlo dataset counted"
expect_grep out.txt "smpc/iae_m_s[1]" "diff: the value named"
expect_exit 1 "diff: a statistic" -- "$exe" diff good.h5 changed_stat.h5
expect_grep out.txt "monte_carlo: metric iae_p_value" "diff: the statistic named"
expect_exit 1 "diff: a Monte Carlo file against a single run" -- "$exe" diff good.h5 single64.h5
expect_grep out.txt "monte_carlo: only in the baseline" "diff: the missing group named"
# Seeds 2^53 and 2^53 + 1 are one double; noise-free runs fly the same with either.
expect_exit 0 "noise-free at 2^53" -- timeout 60 "$exe" run quiet.yaml --quiet --runs 2 \
  --first-seed 9007199254740992 -o s53.h5
expect_exit 0 "noise-free at 2^53 + 1" -- timeout 60 "$exe" run quiet.yaml --quiet --runs 2 \
  --first-seed 9007199254740993 -o s53p1.h5
expect_exit 1 "diff: seeds apart by 1 above 2^53" -- "$exe" diff s53.h5 s53p1.h5
expect_grep out.txt "monte_carlo: metric first_seed: baseline 9007199254740992, candidate 9007199254740993 (compared exactly)" "diff: first_seed exact"
expect_grep out.txt "seed[0]: baseline 9007199254740992, candidate 9007199254740993" "diff: seed dataset exact"

# 8. A full disk under --summary-csv (root: a 64 KiB tmpfs).
if [[ $(id -u) -eq 0 ]] && mkdir disk && mount -t tmpfs -o size=64k tmpfs disk 2>/dev/null; then
  mnt=$work/disk
  for kind in single monte_carlo; do
    if [[ $kind == single ]]; then cmd=(timeout 60 "$exe" run s.yaml --quiet --controllers smpc)
    else cmd=("${mc[@]}" --runs 2); fi
    rm -f disk/*
    expect_exit 0 "$kind: a first row" -- "${cmd[@]}" -o "csv_$kind.h5" --summary-csv disk/rows.csv
    # Rows up to a few bytes before a page: the next row needs a page the full disk lacks.
    "$py" -c "
import sys
p = sys.argv[1]
lines = open(p).read().splitlines(True)
text = ''.join(lines)
while len(text) + len(lines[-1]) < 4096 - 40:
    text += lines[-1]
text += '#' * (4096 - 40 - len(text) - 1) + '\n'
open(p, 'w').write(text)" disk/rows.csv
    dd if=/dev/zero of=disk/fill bs=4096 2>/dev/null
    before=$(sha256sum <disk/rows.csv)
    expect_exit 3 "$kind: full disk" -- "${cmd[@]}" -o "csv_$kind.h5" --summary-csv disk/rows.csv
    expect_grep err.txt "No space left on device" "$kind: full disk said"
    [[ $(sha256sum <disk/rows.csv) == "$before" ]] && ok "$kind: the CSV as it was" ||
      bad "$kind: the CSV changed: $(tail -c 80 disk/rows.csv)"
  done
else
  echo "skipped: the full-disk CSV cases (need root and a tmpfs mount)"
fi

echo "monte carlo reliability: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
