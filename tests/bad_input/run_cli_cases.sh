#!/usr/bin/env bash
# Runs every case of the bad-input corpus through the command line:
#   run_cli_cases.sh PATH/TO/formation-sim PATH/TO/tests/bad_input
# For each CASE.yaml directly in the corpus folder (helpers in includes/ are not cases), runs
#   formation-sim run CASE.yaml -o TMP/out.h5
# in a fresh temporary folder TMP and checks: exit code 2, stderr contains the case's
# "# expect: ..." text ("{controllers}" standing for the controller list's names), and no file at
# all was created in TMP. Then, when the corpus folder has
# set_cases.txt (lines "--set ARGUMENT | EXPECTED MESSAGE TEXT"; '#' lines are comments), runs
#   formation-sim run includes/set_base.yaml --set ARGUMENT -o TMP/out.h5
# for each with the same checks. Every run gets TMPDIR=TMP too, so a temporary file written
# anywhere through TMPDIR would also be caught. Prints "N passed, M failed"; exits 1 on any
# failure, 2 on a usage error.
set -u

if [[ $# -ne 2 ]]; then
  echo "usage: $0 FORMATION_SIM_EXECUTABLE CORPUS_FOLDER" >&2
  exit 2
fi
exe=$1
corpus=$2
if [[ ! -x "$exe" || -d "$exe" ]]; then
  echo "$0: not an executable: $exe" >&2
  exit 2
fi
if [[ ! -d "$corpus" ]]; then
  echo "$0: not a folder: $corpus" >&2
  exit 2
fi
# Absolute paths: each case runs with its temporary folder as the working directory.
exe=$(cd "$(dirname -- "$exe")" && pwd)/$(basename -- "$exe")
corpus=$(cd "$corpus" && pwd)

logs=$(mktemp -d "${TMPDIR:-/tmp}/formation_cli_logs.XXXXXX") || exit 2
trap 'rm -rf -- "$logs"' EXIT

timeout_cmd=()
if command -v timeout >/dev/null 2>&1; then
  timeout_cmd=(timeout 60)
fi

passed=0
failed=0
shopt -s nullglob
cases=("$corpus"/*.yaml)
if [[ ${#cases[@]} -eq 0 ]]; then
  echo "$0: no *.yaml cases in $corpus" >&2
  exit 1
fi

# The controller list's names as `formation-sim help run` lists them ("smpc, mmpc, ..."):
# "{controllers}" in an expected text stands for them.
controllers=$("$exe" help run | sed -n '/^Controllers (/,/^[^ ]/s/^  \([a-z0-9_]*\)  .*/\1/p' |
  paste -sd, - | sed 's/,/, /g')
if [[ -z "$controllers" ]]; then
  echo "$0: no controller list in '$exe help run'" >&2
  exit 2
fi

# check_case NAME EXPECT ARGS...: runs formation-sim ARGS in a fresh folder and checks it.
check_case() {
  local name=$1 expect=$2 placeholder='{controllers}'
  expect=${expect//"$placeholder"/$controllers}
  shift 2
  local work rc created
  local stdout_file="$logs/stdout" stderr_file="$logs/stderr"
  work=$(mktemp -d "${TMPDIR:-/tmp}/formation_cli_case.XXXXXX") || exit 2
  (cd "$work" && TMPDIR="$work" ${timeout_cmd[@]+"${timeout_cmd[@]}"} "$exe" "$@" -o "$work/out.h5") \
      >"$stdout_file" 2>"$stderr_file" </dev/null
  rc=$?

  if [[ $rc -ne 2 ]]; then
    problems+=("exit code $rc, expected 2")
  fi
  if [[ -n "$expect" ]] && ! grep -qF -- "$expect" "$stderr_file"; then
    problems+=("stderr lacks: $expect")
  fi
  if [[ $(wc -l <"$stderr_file") -ne 1 ]]; then
    problems+=("expected one line on stderr, found $(wc -l <"$stderr_file")")
  fi
  # A file's message starts FILE:LINE:COLUMN; a --set's names the argument ("--set K=V: ").
  if ! grep -qE '^formation-sim: (.+:[0-9]+:[0-9]+|--set .+): ' "$stderr_file"; then
    problems+=("no FILE:LINE:COLUMN (or --set ARGUMENT) location in the message")
  fi
  created=$(cd "$work" && find . -mindepth 1 -print | head -n 5)
  if [[ -n "$created" ]]; then
    problems+=("created in the output folder: $(echo "$created" | tr '\n' ' ')")
  fi
  rm -rf -- "$work"

  if [[ ${#problems[@]} -eq 0 ]]; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAIL $name"
    for problem in "${problems[@]}"; do
      echo "  $problem"
    done
    echo "  stderr: $(head -c 2000 "$stderr_file")"
  fi
}

for case_file in "${cases[@]}"; do
  name=$(basename -- "$case_file")
  expect=$(head -n 1 -- "$case_file" | sed -n 's/^# expect: //p')
  problems=()
  if [[ -z "$expect" ]]; then
    problems+=("first line is not '# expect: ...'")
  fi
  check_case "$name" "$expect" run "$case_file"
done

if [[ -f "$corpus/set_cases.txt" ]]; then
  line_number=0
  while IFS= read -r line || [[ -n "$line" ]]; do
    line_number=$((line_number + 1))
    [[ -z "$line" || "$line" == \#* ]] && continue
    problems=()
    argument=${line%% | *}
    expect=${line#* | }
    if [[ "$argument" == "$line" || -z "$expect" ]]; then
      problems+=("set_cases.txt:$line_number is not 'ARGUMENT | EXPECTED'")
    fi
    check_case "set_cases.txt:$line_number --set $argument" "$expect" \
        run "$corpus/includes/set_base.yaml" --set "$argument"
  done <"$corpus/set_cases.txt"
fi

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
