#!/usr/bin/env bash
# sweep.sh keeps grid values literal (docs/testing.md, "Hostile input"):
#   sweep_literal_test.sh FORMATION_SIM SOURCE_DIR
# The README's grid examples run in a folder full of files whose names the values match as
# shell patterns ([30,50] matches a file named 3, limits.speed=[30,50] one named limits.speed=5,
# * everything); each point's --set must reach formation-sim as written. The truth is the text
# of the command line: the values are read back from each point's result file (its attribute
# command_line, h5py) and from sweep.csv, and compared with the values given. Also: -o naming a
# regular file is exit 2 and leaves the file as it was.
set -u
exe=$1
src=$2
py=/usr/bin/python3
work=$(mktemp -d "${TMPDIR:-/tmp}/formation_sweep_literal.XXXXXX") || exit 2
trap 'rm -rf -- "$work"' EXIT
cd "$work" || exit 2
tmp=$work
# shellcheck source=../cli_checks.sh
source "$src/tests/cli_checks.sh"  # passed / failed, ok, bad, expect_exit, expect_grep
"$exe" check "$src/scenarios/paper_turn.yaml" --set duration=2 --set 'controllers=[smpc]' \
  >"$work/s.yaml" || exit 2

# Names every value below matches as a pattern: the characters of the bracket expressions, the
# values with a character replaced by ?, and whole key=value words.
mkdir bait && cd bait || exit 2
for name in 0 2 3 4 5 ',' '[' ']' 'limits.speed=3' 'limits.speed=5' 'limits.speed=[' \
            'mpc.e_max=2' 'mpc.e_max=5' 'mpc.horizon=5' 'mpc.horizon=10' 'x*' ';' \
            'mpc.e_max=2'$'\t''mpc.horizon=5' 'sweep.csv'; do
  : >"$name"
done
touch -- '-o' '--set'
bait_names=$(find . -mindepth 1 | wc -l)

sweep=(timeout 300 bash "$src/scripts/sweep.sh" "$work/s.yaml" --exe "$exe" --jobs 2)
values_in_results() {  # values_in_results DIR KEY: KEY's value per point, from command_line
  "$py" - "$1" "$2" <<'PY'
import glob, shlex, sys
import h5py
folder, key = sys.argv[1], sys.argv[2]
found = []
for path in sorted(glob.glob(folder + "/points/*.h5")):
    with h5py.File(path, "r") as f:
        words = shlex.split(f.attrs["command_line"])
    for i, w in enumerate(words):
        if w == "--set" and words[i + 1].startswith(key + "="):
            found.append(words[i + 1][len(key) + 1:])
print("\n".join(sorted(found)))
PY
}
values_in_csv() {  # values_in_csv CSV KEY
  "$py" -c "
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print('\n'.join(sorted(r[sys.argv[2]] for r in rows)))" "$1" "$2"
}
check_values() {  # check_values NAME DIR KEY EXPECTED (newline-separated, sorted)
  local got
  got=$(values_in_results "$2" "$3")
  if [[ $got == "$4" ]]; then ok "$1: values reached formation-sim as written"
  else bad "$1: result files hold '${got//$'\n'/|}', expected '${4//$'\n'/|}'"; fi
  got=$(values_in_csv "$2/sweep.csv" "$3")
  if [[ $got == "$4" ]]; then ok "$1: sweep.csv holds the values as written"
  else bad "$1: sweep.csv holds '${got//$'\n'/|}', expected '${4//$'\n'/|}'"; fi
}

# The README's examples (README.md, "Sweeps"), in the folder of matching names.
expect_exit 0 "README grid e_max x horizon" -- "${sweep[@]}" --grid mpc.e_max=2,5 \
  --grid mpc.horizon=5,10 -o "$work/turn"
check_values "README grid e_max" "$work/turn" mpc.e_max $'2\n2\n5\n5'
check_values "README grid horizon" "$work/turn" mpc.horizon $'10\n10\n5\n5'
expect_exit 0 "README bracket values, comma form" -- "${sweep[@]}" \
  --grid 'limits.speed=[30,50],[35,45]' -o "$work/speed_comma"
check_values "bracket values, comma form" "$work/speed_comma" limits.speed $'[30,50]\n[35,45]'
expect_exit 0 "README bracket values, semicolon form" -- "${sweep[@]}" \
  --grid 'limits.speed=[30,50];[35,45]' -o "$work/speed_semicolon"
check_values "bracket values, semicolon form" "$work/speed_semicolon" limits.speed \
  $'[30,50]\n[35,45]'
# A fixed --set with a pattern in it, beside a grid.
expect_exit 0 "bracket --set beside a grid" -- "${sweep[@]}" --set 'limits.speed=[30,50]' \
  --grid 'mpc.horizon=5' -o "$work/fixed"
got=$(values_in_results "$work/fixed" limits.speed)
[[ $got == '[30,50]' ]] && ok "fixed --set kept literal" || bad "fixed --set reached as '$got'"
# The bait is untouched (nothing was written into the current folder).
n=$(find . -mindepth 1 | wc -l)
[[ $n -eq "$bait_names" ]] && ok "the current folder unchanged ($n names)" || bad "current folder: $n names"

# -o onto something that is not a folder: exit 2, the file unchanged, nothing made.
printf 'keep\n' >"$work/regular"
expect_exit 2 "-o a regular file" -- "${sweep[@]}" --grid mpc.horizon=5 -o "$work/regular"
expect_grep "$work/err.txt" "not a folder" "-o a regular file: said so"
[[ $(cat "$work/regular") == keep ]] && ok "-o a regular file: unchanged" || bad "-o file changed"
expect_exit 2 "-o below a regular file" -- "${sweep[@]}" --grid mpc.horizon=5 \
  -o "$work/regular/sub"
expect_grep "$work/err.txt" "cannot create the folder" "-o below a regular file: said so"

echo "sweep literal values: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
