#!/usr/bin/env bash
# docs/scenario-format.md's generated block (between the BEGIN/END formation-sim schema markers)
# must be exactly the output of `formation-sim schema`:
#   schema_doc_test.sh FORMATION_SIM DOC [UPDATE_SCRIPT]
# With UPDATE_SCRIPT (scripts/update_schema_doc.sh), also checks that it restores a stale copy.
set -u
exe=$1
doc=$2
begin='<!-- BEGIN formation-sim schema -->'
end='<!-- END formation-sim schema -->'
block=$(awk -v begin="$begin" -v end="$end" '$0 == end { inside = 0 } inside { print } $0 == begin { inside = 1 }' "$doc")
if ! grep -qxF -- "$begin" "$doc" || ! grep -qxF -- "$end" "$doc"; then
  echo "FAIL: $doc lacks the lines '$begin' and '$end'" >&2
  exit 1
fi
if ! output=$("$exe" schema); then
  echo "FAIL: '$exe schema' failed" >&2
  exit 1
fi
if [[ "$block" != "$output" ]]; then
  diff <(printf '%s\n' "$block") <(printf '%s\n' "$output") >&2
  echo "FAIL: the schema block of $doc differs from '$exe schema' (above: < doc, > output)." >&2
  echo "Run: scripts/update_schema_doc.sh $exe" >&2
  exit 1
fi
if [[ $# -ge 3 ]]; then
  work=$(mktemp -d "${TMPDIR:-/tmp}/schema_doc.XXXXXX") || exit 1
  trap 'rm -rf -- "$work"' EXIT
  # A stale block (one row dropped, one added) with prose around the markers.
  { echo "prose before"; echo "$begin"; printf '%s\n' "$output" | sed '3d'; echo "| stale |";
    echo "$end"; echo "prose after"; } >"$work/doc.md"
  if ! bash "$3" "$exe" "$work/doc.md"; then
    echo "FAIL: $3 failed" >&2
    exit 1
  fi
  expected=$(echo "prose before"; echo "$begin"; printf '%s\n' "$output"; echo "$end"; echo "prose after")
  if [[ "$(cat "$work/doc.md")" != "$expected" ]]; then
    echo "FAIL: $3 did not rewrite exactly the block between the markers" >&2
    diff <(printf '%s\n' "$expected") "$work/doc.md" >&2
    exit 1
  fi
fi
echo "the schema block of $doc is up to date"
