#!/usr/bin/env bash
# Pins the SMPC-vs-MMPC verdict of the golden scenarios: `compare` on each fresh result must say
# what tests/golden/verdicts.txt recorded when the golden files were blessed (whatever it was).
# Also checks that the golden files, the verdict lines and the fresh results name the same cases.
# Usage: check_verdicts.sh FORMATION_SIM FRESH_DIR GOLDEN_DIR
set -uo pipefail
exe=$1
fresh=$2
golden=$3
failed=0
names() { for f in "$1"/*.h5; do [ -e "$f" ] && basename "$f" .h5; done | sort; }
recorded=$(cut -d' ' -f1 "$golden/verdicts.txt" | sort)
if [ "$recorded" != "$(names "$golden")" ] || [ "$recorded" != "$(names "$fresh")" ]; then
  echo "FAILED: cases differ: verdicts.txt [$recorded], golden [$(names "$golden")], fresh [$(names "$fresh")]"
  failed=1
fi
while read -r name want; do
  [ -n "$name" ] || continue
  got=$("$exe" compare "$fresh/$name.h5" --json |
        /usr/bin/python3 -c 'import json, sys; print(json.load(sys.stdin)["verdict"])')
  if [ "$got" = "$want" ]; then echo "ok: $name: $got"; else
    echo "FAILED: $name: compare says '$got', verdicts.txt recorded '$want'"
    "$exe" compare "$fresh/$name.h5"
    failed=1
  fi
done <"$golden/verdicts.txt"
exit $failed
