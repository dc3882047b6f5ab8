#!/usr/bin/env bash
# Shows that a re-bless of tests/golden/ changed the file format only: every dataset and
# attribute of each golden file at git revision REV (default: the revision before the last
# commit that changed tests/golden/) is in the current file with the same value
# (tests/analysis/same_values.py, h5py; an int64 count equals the same float64 count), and lists
# what the current files add or store with another type.
#
#   scripts/golden_same_values.sh [REV]
#
# resolved_yaml and version are not compared (they name the build and every scenario key, so
# they change whenever a key is added). Exit 1 when a value differs.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
rev=${1:-$(git log -n 1 --format=%H -- tests/golden)~1}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
for f in tests/golden/*.h5; do
  name=$(basename "$f")
  if ! git cat-file -e "$rev:$f" 2>/dev/null; then
    echo "== $name: not in $rev"; continue
  fi
  git show "$rev:$f" >"$work/$name"
  echo "== $name ($rev -> working tree)"
  /usr/bin/python3 tests/analysis/same_values.py --ignore-root resolved_yaml --ignore-root version \
      "$work/$name" "$f" || status=1
done
exit $status
