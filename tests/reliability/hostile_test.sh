#!/usr/bin/env bash
# Hostile files and paths, end to end through the formation-sim executable:
#   hostile_test.sh FORMATION_SIM SOURCE_DIR
# Inputs that are not regular files or too large, hostile HDF5 given to compare, diff and
# plot.py, size limits, unsafe scenario names, -o onto special files, symlinks, inputs and
# read-only results, the summary CSV checked first, stdout write errors, sweep.sh grid values,
# and the messages for tabs, CR-only line ends, long numbers and empty --controllers entries
# (docs/testing.md, "Hostile input"). Every command runs under `timeout`: a hang fails.
# Prints "N passed, M failed"; exits 1 on any failure.
set -u
exe=$1
src=$2
py=/usr/bin/python3
work=$(mktemp -d "${TMPDIR:-/tmp}/formation_hostile.XXXXXX") || exit 2
trap 'rm -rf -- "$work"' EXIT
cd "$work" || exit 2
tmp=$work
# shellcheck source=../cli_checks.sh
source "$src/tests/cli_checks.sh"  # passed / failed, ok, bad
# expect NAME RC GREP: the last command's exit code (in $rc) is RC and stderr (file err)
# contains GREP (fixed string)
expect() {
  if [[ $rc -eq $2 ]] && grep -qF -- "$3" err; then ok "$1: exit $rc"
  else bad "$1: exit $rc (expected $2), stderr: $(head -c 300 err)"; fi
}
run() { timeout 20 "$exe" "$@" >out.txt 2>err; rc=$?; }
"$exe" check "$src/scenarios/paper_turn.yaml" >s.yaml || exit 2
quick=(--quiet --controllers smpc --set duration=2)

# 1. Inputs that are not regular files, unreadable or too large: exit 2 at once.
mkfifo fifo
run check /dev/zero;        expect "scenario /dev/zero" 2 "it is a character device, not a regular file"
run check fifo;             expect "scenario FIFO" 2 "it is a FIFO, not a regular file"
run check /proc/self/mem;   expect "scenario /proc/self/mem" 2 "read error"
run check .;                expect "scenario folder" 2 "it is a directory"
printf 'include: /dev/urandom\nduration: 10\n' >inc_dev.yaml
run check inc_dev.yaml;     expect "include /dev/urandom" 2 "inc_dev.yaml:1:10: include: expected a readable file"
printf 'include: fifo\nduration: 10\n' >inc_fifo.yaml
run check inc_fifo.yaml;    expect "include FIFO" 2 "it is a FIFO"
head -c 5000000 /dev/zero | tr '\0' '#' >big.yaml
run check big.yaml;         expect "5 MB scenario" 2 "it is larger than 4194304 bytes"

# 2. Hostile HDF5: exit 2 naming the object, never a hang, an abort or a traceback.
"$exe" run s.yaml -o good.h5 "${quick[@]}" || exit 2
mkdir h5
$py "$src/tests/reliability/hostile_h5.py" good.h5 h5 >cases.txt || exit 2
while read -r name where; do
  run compare "h5/$name.h5"
  expect "compare $name" 2 "$where"
  run diff good.h5 "h5/$name.h5"
  expect "diff $name" 2 "$where"
done <cases.txt
while read -r name where; do
  rc=0; timeout 60 $py "$src/scripts/plot.py" "h5/$name.h5" -o figs >out.txt 2>err || rc=$?
  if [[ $name == cycle || $name == ctrl ]]; then  # plot.py reads fixed paths only
    ! grep -q Traceback err && ok "plot.py $name: no traceback (exit $rc)" || bad "plot.py $name: $(tail -3 err)"
    continue
  fi
  expect "plot.py $name" 2 "/$where"
  ! grep -q Traceback err || bad "plot.py $name: traceback"
done <cases.txt

# 3. Size limits, at validation.
{ echo "duration: 1"; echo "leader: {speed: 40}"; echo "followers:"
  for i in $(seq 1 101); do echo "  - {name: f$i, relative: [-$((100 + 10 * i)), 40], target: [-$((40 + 10 * i)), 30]}"; done
} >many.yaml
run check many.yaml;        expect "101 followers" 2 "followers: expected at most 100 followers"
run run s.yaml --set duration=1000000 --set dt=0.1 -o long.h5
expect "10^7 steps" 2 "estimated memory, found 10000000 steps x 2 controllers x 1 followers"
[[ ! -e long.h5 ]] && ok "10^7 steps: nothing written" || bad "10^7 steps: long.h5 written"

# 4. Scenario names in the default path; control characters escaped on the terminal.
mkdir names && cd names || exit 2
run run ../s.yaml "${quick[@]}" --set 'name="../../escape"'
expect "name ../../escape" 2 "it holds a path separator"
run run ../s.yaml "${quick[@]}" --set 'name="a\0b"'
expect "name with NUL" 2 'holds a NUL character'
run run ../s.yaml "${quick[@]}" --set 'name="red\e[31m"'
expect "name with ESC" 2 'red\x1b[31m'
if grep -q $'\x1b' err; then bad "ESC reached the terminal"; else ok "ESC escaped as \\x1b"; fi
[[ -z $(ls -A | grep -v -e '^err$' -e '^out.txt$') && ! -e ../../escape.h5 ]] && ok "bad names: nothing written" || bad "bad names: $(ls -A)"
mkdir results && ln -s ../../outside.h5 results/linked.h5
run run ../s.yaml "${quick[@]}" --set 'name="linked"'
expect "results/<name>.h5 a symlink out of results/" 2 "is a symlink, which could lead out of results/"
[[ ! -e ../outside.h5 ]] && ok "symlink out of results/: nothing written" || bad "written outside"
cd .. || exit 2

# 5. Includes: an included file's text is not quoted; --confine-includes.
printf 'root:$6$SECRETHASH [\n' >secret
printf 'include: secret\nduration: 10\n' >inc_secret.yaml
run check inc_secret.yaml
if [[ $rc -eq 2 ]] && ! grep -q SECRETHASH err; then ok "include of a non-YAML file: content not quoted"; else bad "include: $(cat err)"; fi
printf 'include: /etc/hostname\nduration: 10\n' >inc_abs.yaml
run check inc_abs.yaml --confine-includes
expect "--confine-includes, absolute" 2 "expected an include inside the scenario's folder"
mkdir -p sub && ln -sf /etc/hostname sub/link.yaml && printf 'include: sub/link.yaml\n' >inc_link.yaml
run check inc_link.yaml --confine-includes
expect "--confine-includes, symlink out" 2 "(/etc/hostname)"
cp "$src/configs/paper.yaml" sub/paper.yaml
printf 'include: sub/paper.yaml\nduration: 4\nleader: {speed: 40}\nfollower: {relative: [-100, -100]}\nformation: {target: [-50, -50]}\n' >inc_ok.yaml
run check inc_ok.yaml --confine-includes
[[ $rc -eq 0 ]] && ok "--confine-includes, inside: exit 0" || bad "--confine-includes inside: $(cat err)"

# 6. -o onto special files, symlinks, inputs, read-only results.
run run s.yaml -o fifo "${quick[@]}";      expect "-o FIFO" 3 "it is a FIFO, not a regular file"
[[ -p fifo ]] && ok "-o FIFO: still a FIFO" || bad "-o FIFO: replaced"
run run s.yaml -o /dev/null "${quick[@]}"; expect "-o /dev/null" 3 "it is a character device"
[[ -c /dev/null ]] && ok "/dev/null still a device" || bad "/dev/null replaced"
cp s.yaml s_copy.yaml
run run s.yaml -o s.yaml "${quick[@]}";    expect "-o the scenario" 2 "it is the input file"
cmp -s s.yaml s_copy.yaml && ok "-o the scenario: input unchanged" || bad "-o the scenario: input changed"
cp sub/paper.yaml sub/paper_copy.yaml
run run inc_ok.yaml -o sub/paper.yaml "${quick[@]}"; expect "-o an include" 2 "it is the input file"
cmp -s sub/paper.yaml sub/paper_copy.yaml && ok "-o an include: unchanged" || bad "-o an include changed"
mkdir target && ln -s target/real.h5 link.h5
run run s.yaml -o link.h5 "${quick[@]}"
[[ $rc -eq 0 && -L link.h5 && -f target/real.h5 && ! -L target/real.h5 ]] &&
  ok "-o a symlink: written through, the link kept" || bad "-o symlink: rc $rc $(ls -la)"
[[ $(ls -A target) == real.h5 ]] && ok "symlink: no temporary file left" || bad "symlink: $(ls -A target)"
cp good.h5 ro.h5 && chmod a-w ro.h5
run run s.yaml -o ro.h5 "${quick[@]}" --set seed=7
expect "-o read-only result" 3 "the existing file is read-only"
cmp -s good.h5 ro.h5 && ok "read-only result: unchanged" || bad "read-only result changed"
run run s.yaml -o ro.h5 "${quick[@]}" --set seed=7 --force
[[ $rc -eq 0 ]] && ! cmp -s good.h5 ro.h5 && ok "--force replaces it" || bad "--force: rc $rc"

# 7. A summary-CSV header mismatch is found before the run: exit 2, no result written.
printf 'scenario,controller,other\n' >sum.csv
run run s.yaml -o csv.h5 "${quick[@]}" --summary-csv sum.csv
expect "CSV header mismatch" 2 "has a different header than this run"
[[ ! -e csv.h5 ]] && ok "CSV mismatch: no HDF5 written" || bad "CSV mismatch: csv.h5 written"

# 8. Standard output that cannot be written: exit 3.
for args in "check s.yaml" "schema" "compare good.h5" "diff good.h5 good.h5" "run s.yaml -o full.h5 --controllers smpc --set duration=2"; do
  # shellcheck disable=SC2086
  timeout 20 "$exe" $args >/dev/full 2>err; rc=$?
  expect "$args > /dev/full" 3 "cannot write to standard output"
done

# 9. Messages.
printf 'duration: 10\nleader:\n\tspeed: 40\n' >tab.yaml
run check tab.yaml;  expect "tab indentation" 2 "found a tab in the indentation of line 3"
printf 'duration: 10\rleader:\r  speed: 40\r' >cr.yaml
run check cr.yaml;   expect "CR-only line ends" 2 "found CR-only line endings"
{ printf 'duration: '; head -c 1000000 /dev/zero | tr '\0' '1'; printf '\n'; } >num.yaml
run check num.yaml;  expect "1 MB number" 2 "... (1000000 characters)"
[[ $(wc -c <err) -lt 1000 ]] && ok "1 MB number: message cut ($(wc -c <err) bytes)" || bad "number echoed whole"
run run s.yaml -o c.h5 --controllers '';        expect "--controllers ''" 2 "found an empty name"
run run s.yaml -o c.h5 --controllers smpc,,mmpc; expect "--controllers smpc,,mmpc" 2 "found an empty name"

# 10. sweep.sh: a TAB in a grid value, a value given twice.
sweep=(timeout 20 bash "$src/scripts/sweep.sh" s.yaml --exe "$exe" -o sweep)
"${sweep[@]}" --grid $'mpc.horizon=5,6\t--set=seed=1' 2>err; rc=$?
expect "sweep: TAB in a value" 2 "a value holds a TAB"
"${sweep[@]}" --grid 'mpc.horizon=5,5' 2>err; rc=$?
expect "sweep: value twice" 2 "value '5' given twice"
[[ ! -e sweep ]] && ok "sweep: nothing made" || bad "sweep: folder made"

echo "$passed passed, $failed failed"
((failed == 0))
