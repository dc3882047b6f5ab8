#!/usr/bin/env bash
# docs/scenario-format.md's generated block (between the BEGIN/END formation-sim schema markers)
# must be exactly the output of `formation-sim schema`:
#   schema_doc_test.sh FORMATION_SIM DOC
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
echo "the schema block of $doc is up to date"
