#!/usr/bin/env bash
# Runs every case of the bad-input corpus through the command line:
#   run_cli_cases.sh PATH/TO/formation-sim PATH/TO/tests/bad_input
# For each CASE.yaml directly in the corpus folder (helpers in includes/ are not cases), runs
#   formation-sim run CASE.yaml -o TMP/out.h5
# in a fresh temporary folder TMP and checks: exit code 2, stderr contains the case's
# "# expect: ..." text, and no file at all was created in TMP. Prints "N passed, M failed";
# exits 1 on any failure, 2 on a usage error.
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

for case_file in "${cases[@]}"; do
  name=$(basename -- "$case_file")
  expect=$(head -n 1 -- "$case_file" | sed -n 's/^# expect: //p')
  problems=()
  if [[ -z "$expect" ]]; then
    problems+=("first line is not '# expect: ...'")
  fi

  work=$(mktemp -d "${TMPDIR:-/tmp}/formation_cli_case.XXXXXX") || exit 2
  stdout_file="$logs/stdout"
  stderr_file="$logs/stderr"
  (cd "$work" && ${timeout_cmd[@]+"${timeout_cmd[@]}"} "$exe" run "$case_file" -o "$work/out.h5") \
      >"$stdout_file" 2>"$stderr_file" </dev/null
  rc=$?

  if [[ $rc -ne 2 ]]; then
    problems+=("exit code $rc, expected 2")
  fi
  if [[ -n "$expect" ]] && ! grep -qF -- "$expect" "$stderr_file"; then
    problems+=("stderr lacks: $expect")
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
done

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
