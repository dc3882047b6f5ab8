# Shared by the end-to-end bash tests (source it after setting tmp, the test's scratch folder):
# pass/fail counters and the two checks they all use.
passed=0
failed=0
ok() { passed=$((passed + 1)); echo "ok: $1"; }
bad() { failed=$((failed + 1)); echo "FAILED: $1"; }
expect_exit() {  # expect_exit CODE NAME -- command...   (stdout in out.txt, stderr in err.txt)
  local want=$1 name=$2
  shift 3
  "$@" >"$tmp/out.txt" 2>"$tmp/err.txt"
  local got=$?
  if [ "$got" -eq "$want" ]; then ok "$name (exit $got)"; else
    bad "$name: exit $got, expected $want"; cat "$tmp/out.txt" "$tmp/err.txt"; fi
}
expect_grep() {  # expect_grep FILE PATTERN NAME   (fixed string)
  if grep -qF -- "$2" "$1"; then ok "$3"; else bad "$3: no '$2' in"; cat "$1"; fi
}
