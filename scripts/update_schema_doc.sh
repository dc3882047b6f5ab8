#!/usr/bin/env bash
# Rewrites, in place, the block of docs/scenario-format.md between the lines
#   <!-- BEGIN formation-sim schema -->
#   <!-- END formation-sim schema -->
# with the output of `EXE schema`:
#   scripts/update_schema_doc.sh build/apps/formation-sim/formation-sim [DOC]
# DOC defaults to docs/scenario-format.md next to this script. Exits 1 when the markers are
# missing (each must be on its own line, once) or EXE fails; 2 on a usage error.
set -euo pipefail

if [[ $# -lt 1 || $# -gt 2 ]]; then
  echo "usage: $0 FORMATION_SIM_EXECUTABLE [DOC]" >&2
  exit 2
fi
exe=$1
doc=${2:-$(cd "$(dirname -- "$0")/.." && pwd)/docs/scenario-format.md}
begin='<!-- BEGIN formation-sim schema -->'
end='<!-- END formation-sim schema -->'

if [[ "$(grep -cxF -- "$begin" "$doc")" != 1 || "$(grep -cxF -- "$end" "$doc")" != 1 ]]; then
  echo "$0: $doc must hold each of the lines '$begin' and '$end' exactly once" >&2
  exit 1
fi
table=$(mktemp "${TMPDIR:-/tmp}/schema_table.XXXXXX")
out=$(mktemp "${TMPDIR:-/tmp}/schema_doc.XXXXXX")
trap 'rm -f -- "$table" "$out"' EXIT
"$exe" schema >"$table"
awk -v begin="$begin" -v end="$end" -v table="$table" '
  $0 == begin { print; while ((getline line < table) > 0) print line; skipping = 1; next }
  $0 == end { skipping = 0 }
  !skipping { print }
' "$doc" >"$out"
cat "$out" >"$doc"
