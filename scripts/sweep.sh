#!/usr/bin/env bash
# Parameter sweep over formation-sim: the full cross product of --grid values, run in parallel
# on this machine (or sliced over a Slurm job array, see scripts/sweep.slurm), one result file
# and one summary CSV per point, merged into DIR/sweep.csv with a row per (point, controller).
#
#   scripts/sweep.sh SCENARIO.yaml --grid KEY=V1,V2,... [--grid ...] [--set KEY=VALUE]...
#                    [--jobs N] [-o DIR] [--exe PATH] [--slice I/N] [--list-points]
#   scripts/sweep.sh --merge DIR
#
# Values: a --grid list is split on ';' when it contains one, otherwise on the commas outside
# brackets and quotes, so 'limits.speed=[30,50],[35,45]' and 'limits.speed=[30,50];[35,45]'
# both give the two values [30,50] and [35,45]. Each value is passed to `formation-sim run
# --set KEY=VALUE` unchanged (a YAML value).
#
# Point order: the cross product with the first --grid varying slowest (nested loops in the
# order given). That order is the row order of sweep.csv, whatever order the points finish in.
# Point id: the key=value set made file-name safe, plus 8 hex digits of the 32-bit FNV-1a hash
# of the exact "k1=v1,k2=v2" text (so ids that sanitize alike still differ), e.g.
#   mpc.e_max-1_mpc.horizon-5-1a2b3c4d
# Reuse: a point is complete when DIR/points/<id>.h5, <id>.csv and <id>.hash exist and <id>.hash
# holds the SHA-1 of the point's resolved scenario (`formation-sim check SCENARIO --set ...`:
# includes, --set and grid values applied) as it is now; a complete point is reused, any other
# runs (again). A point is run into temporary names and moved into place only after
# formation-sim succeeded, so an interrupted sweep (Ctrl-C, a killed job) resumes where it
# stopped when rerun with the same -o, and values added to a --grid run only the new points.
# One folder holds one scenario file, one set of --set values and one set of --grid keys
# (DIR/sweep.conf); another is refused. The last line counts the points: "12 points: 9 done
# (3 reused), 2 failed, 1 interrupted" (", N not started" when a Ctrl-C came first).
# --slice I/N: run only the points with index i (0-based, in point order) where i % N == I
# (round robin: neighbouring points often cost alike, so this balances the tasks) and write
# DIR/tasks/task-I-of-N.csv; no sweep.csv. --merge DIR then builds DIR/sweep.csv from the point
# list stored in DIR/points.list, with the same code the local sweep uses.
# Exit codes: 0 done; 2 usage or input error (an -o that names a file, not a folder; the first
# pending point is checked with `formation-sim check` before anything runs; a point whose
# values formation-sim rejects fails alone and the sweep ends with 2); 3 a point failed to run
# (the others still run; rerun to retry it); 130 interrupted. Values are never expanded by the
# shell (no globbing, no word splitting): `[30,50]` stays `[30,50]` whatever files are around.
set -euo pipefail

usage() {   # usage EXIT_CODE: the header comment, to stderr on a usage error
  if (($1)); then sed -n '2,37p' "$0" | sed 's/^# \{0,1\}//' >&2
  else sed -n '2,37p' "$0" | sed 's/^# \{0,1\}//'; fi
  exit "$1"
}
die() { echo "sweep.sh: $*" >&2; exit 2; }

repo_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
scenario=""
exe="$repo_dir/build/apps/formation-sim/formation-sim"
# Installed (share/formation/scripts/, docs/library.md): the prefix's bin/formation-sim.
[[ -x $exe || ! -x $repo_dir/../../bin/formation-sim ]] || exe=$(cd "$repo_dir/../../bin" && pwd)/formation-sim
jobs=""
out_dir=""
slice=""
list_only=0
merge_dir=""
grid_specs=()
fixed_sets=()

while (($#)); do
  case "$1" in
    --grid) (($# >= 2)) || die "--grid needs KEY=V1,V2,..."; grid_specs+=("$2"); shift 2 ;;
    --grid=*) grid_specs+=("${1#--grid=}"); shift ;;
    --set) (($# >= 2)) || die "--set needs KEY=VALUE"; fixed_sets+=("$2"); shift 2 ;;
    --set=*) fixed_sets+=("${1#--set=}"); shift ;;
    --jobs|-j) (($# >= 2)) || die "--jobs needs a number"; jobs=$2; shift 2 ;;
    -o|--output) (($# >= 2)) || die "-o needs a folder"; out_dir=$2; shift 2 ;;
    --exe) (($# >= 2)) || die "--exe needs a path"; exe=$2; shift 2 ;;
    --slice) (($# >= 2)) || die "--slice needs I/N"; slice=$2; shift 2 ;;
    --list-points) list_only=1; shift ;;
    --merge) (($# >= 2)) || die "--merge needs the sweep folder"; merge_dir=$2; shift 2 ;;
    -h|--help) usage 0 ;;
    -*) die "unknown option '$1' (see --help)" ;;
    *) [[ -z $scenario ]] || die "more than one scenario given: '$scenario' and '$1'"
       scenario=$1; shift ;;
  esac
done

# ---- merge: DIR/points.list (one id per line, point order) -> DIR/sweep.csv ------------------
# Concatenates the per-point CSVs with one header; every point must be complete and every
# header identical. Written atomically (temporary file, then rename).
merge_points() {
  local dir=$1 list="$1/points.list" header="" id first=1 missing=0
  [[ -f $list ]] || die "$list: no point list (not a sweep folder?)"
  local tmp="$dir/.sweep.csv.tmp.$$"
  : >"$tmp"
  while IFS= read -r id; do
    [[ -n $id ]] || continue
    local csv="$dir/points/$id.csv"
    if [[ ! -f $csv || ! -f "$dir/points/$id.h5" ]]; then
      echo "sweep.sh: point $id is not complete ($csv missing)" >&2
      missing=$((missing + 1)); continue
    fi
    local h
    h=$(head -n 1 "$csv")
    if ((first)); then
      header=$h; echo "$h" >>"$tmp"; first=0
    elif [[ $h != "$header" ]]; then
      rm -f "$tmp"; die "$csv: header differs from the first point's: '$h' vs '$header'"
    fi
    tail -n +2 "$csv" >>"$tmp"
  done <"$list"
  if ((missing)); then
    rm -f "$tmp"
    echo "sweep.sh: $missing point(s) incomplete; rerun the sweep to finish them" >&2
    exit 3
  fi
  mv -f "$tmp" "$dir/sweep.csv"
  echo "$dir/sweep.csv"
}

if [[ -n $merge_dir ]]; then
  [[ -z $scenario && ${#grid_specs[@]} -eq 0 ]] || die "--merge DIR takes no other arguments"
  merge_points "${merge_dir%/}"
  exit 0
fi

[[ -n $scenario ]] || die "no scenario given (see --help)"
[[ -f $scenario ]] || die "$scenario: no such scenario file"
((${#grid_specs[@]})) || die "no --grid given"

# ---- the point list -------------------------------------------------------------------------
# split_values LIST: one value per line, split as described at the top.
split_values() {
  local s=$1
  if [[ $s == *";"* ]]; then
    # read -a splits without pathname expansion: a value is never taken as a file pattern.
    local parts part
    IFS=';' read -r -a parts <<<"$s"
    for part in "${parts[@]}"; do printf '%s\n' "$part"; done
    return
  fi
  local depth=0 quote="" cur="" c i
  for ((i = 0; i < ${#s}; i++)); do
    c=${s:i:1}
    if [[ -n $quote ]]; then
      [[ $c == "$quote" ]] && quote=""
    elif [[ $c == '"' || $c == "'" ]]; then quote=$c
    elif [[ $c == '[' || $c == '{' ]]; then depth=$((depth + 1))
    elif [[ $c == ']' || $c == '}' ]]; then depth=$((depth - 1))
    elif [[ $c == ',' && $depth -eq 0 ]]; then printf '%s\n' "$cur"; cur=""; continue
    fi
    cur+=$c
  done
  printf '%s\n' "$cur"
}

grid_keys=()
grid_values=()   # grid_values[g] = the values of key g, newline-separated
declare -A seen_keys=()
for spec in "${grid_specs[@]}"; do
  [[ $spec == *=* ]] || die "--grid '$spec': expected KEY=V1,V2,..."
  key=${spec%%=*}
  vals=${spec#*=}
  [[ $key =~ ^[A-Za-z_][A-Za-z0-9_.]*(\[[0-9]+\][A-Za-z0-9_.]*)*$ ]] ||
    die "--grid '$spec': '$key' is not a dotted key"
  [[ -z ${seen_keys[$key]:-} ]] || die "--grid: key '$key' given twice"
  seen_keys[$key]=1
  # A TAB would split a point into an extra --set, a newline an extra value (points are
  # TAB-joined, values newline-separated); a repeated value would run one point twice at once
  # into the same temporary names.
  [[ $vals != *$'\t'* && $vals != *$'\n'* && $vals != *$'\r'* ]] ||
    die "--grid '${spec//[$'\t\n\r']/?}': a value holds a TAB, CR or newline"
  values=$(split_values "$vals")
  declare -A seen_values=()
  while IFS= read -r v; do
    [[ -n $v ]] || die "--grid '$spec': empty value"
    [[ -z ${seen_values[$v]:-} ]] || die "--grid '$spec': value '$v' given twice"
    seen_values[$v]=1
  done <<<"$values"
  unset seen_values
  grid_keys+=("$key")
  grid_values+=("$values")
done
for s in "${fixed_sets[@]}"; do
  [[ $s == *=* ]] || die "--set '$s': expected KEY=VALUE"
  [[ $s != *$'\n'* ]] || die "--set: a value holds a newline"
  [[ -z ${seen_keys[${s%%=*}]:-} ]] || die "--set '$s': key '${s%%=*}' is also a --grid key"
done

# Cross product, first key slowest: each point is "k1=v1<TAB>k2=v2..." on one line.
points=("")
for g in "${!grid_keys[@]}"; do
  next=()
  for p in "${points[@]}"; do
    while IFS= read -r v; do
      if [[ -z $p ]]; then next+=("${grid_keys[g]}=$v"); else next+=("$p"$'\t'"${grid_keys[g]}=$v"); fi
    done <<<"${grid_values[g]}"
  done
  points=("${next[@]}")
done

# The stable id of a point (tab-separated key=value set), in pure bash (no fork per point):
# readable part plus the 32-bit FNV-1a hash of the bytes of "k1=v1,k2=v2", 8 hex digits.
point_id() {   # point_id POINT -> $REPLY
  local text=${1//$'\t'/,} hash=2166136261 i code
  local LC_ALL=C
  for ((i = 0; i < ${#text}; i++)); do
    printf -v code '%d' "'${text:i:1}"
    hash=$(( ((hash ^ (code & 255)) * 16777619) & 0xffffffff ))
  done
  local readable=${text//=/-}
  readable=${readable//,/_}
  readable=${readable//[^A-Za-z0-9._-]/_}
  printf -v REPLY '%s-%08x' "${readable:0:96}" "$hash"
}
ids=()
declare -A seen_ids=()
for p in "${points[@]}"; do
  point_id "$p"
  # Two points with one id (a hash collision) would write the same files at once.
  [[ -z ${seen_ids[$REPLY]:-} ]] || die "points '${seen_ids[$REPLY]//$'\t'/,}' and '${p//$'\t'/,}' share the id $REPLY"
  seen_ids[$REPLY]=$p
  ids+=("$REPLY")
done
unset seen_ids

if ((list_only)); then
  for i in "${!points[@]}"; do printf '%s\t%s\n' "${ids[i]}" "${points[i]}"; done
  exit 0
fi

# ---- slice ----------------------------------------------------------------------------------
slice_index=0 slice_count=1
if [[ -n $slice ]]; then
  [[ $slice =~ ^([0-9]+)/([0-9]+)$ ]] || die "--slice '$slice': expected I/N with 0 <= I < N"
  slice_index=$((10#${BASH_REMATCH[1]})); slice_count=$((10#${BASH_REMATCH[2]}))
  ((slice_count >= 1 && slice_index < slice_count)) ||
    die "--slice '$slice': expected I/N with 0 <= I < N"
fi

[[ -x $exe ]] || die "$exe: formation-sim not found or not executable (build it, or pass --exe)"
if [[ -z $jobs ]]; then jobs=$(nproc 2>/dev/null || echo 1); fi
[[ $jobs =~ ^[1-9][0-9]*$ ]] || die "--jobs '$jobs': expected a positive integer"

# Configuration text: what the rows of one sweep folder must share: the scenario file, the --set
# values and the --grid keys (not their values: a grid may grow, its complete points are
# reused). A rerun (or another Slurm task) into the same folder with a different scenario, --set
# or set of --grid keys is refused.
scenario_abs=$(cd "$(dirname "$scenario")" && pwd)/$(basename "$scenario")
config=$(printf 'scenario=%s\n' "$scenario_abs"
         for s in "${fixed_sets[@]}"; do printf 'set=%s\n' "$s"; done
         for key in "${grid_keys[@]}"; do printf 'key=%s\n' "$key"; done)
if [[ -z $out_dir ]]; then
  base=$(basename "$scenario"); base=${base%.*}
  out_dir="$repo_dir/sweeps/$base-$(printf '%s' "$config" | sha1sum | cut -c1-8)"
fi
out_dir=${out_dir%/}
[[ ! -e $out_dir || -d $out_dir ]] || die "-o '$out_dir': not a folder (it exists as another kind of file)"
mkdir -p -- "$out_dir/points" 2>/dev/null || die "-o '$out_dir': cannot create the folder $out_dir/points"
write_atomic() {   # write_atomic FILE TEXT
  local tmp="$1.tmp.$$"
  printf '%s\n' "$2" >"$tmp" && mv -f "$tmp" "$1"
}
# A signal before any point has started (while the folder is prepared and the points' scenarios
# are checked, which takes a while under a slow build) also ends the sweep with exit 130 and
# leaves nothing half-written: this process's write_atomic temporaries go. The trap below
# replaces this one once points can be running.
stop_before_running() {
  trap '' INT TERM
  rm -f "$out_dir"/*.tmp.$$
  echo "sweep.sh: interrupted before any point ran; rerun the same command to resume" >&2
  exit 130
}
trap stop_before_running INT TERM
if [[ -f $out_dir/sweep.conf ]]; then
  # Folders of the earlier form list "grid=KEY=VALUES": compared by their keys.
  [[ $(sed -E 's/^grid=([^=]*)=.*/key=\1/' "$out_dir/sweep.conf") == "$config" ]] ||
    die "$out_dir was made by a different sweep (see $out_dir/sweep.conf; one folder holds one scenario, one --set list and one set of --grid keys); use another -o"
fi
[[ -f $out_dir/sweep.conf && $(cat "$out_dir/sweep.conf") == "$config" ]] ||
  write_atomic "$out_dir/sweep.conf" "$config"
write_atomic "$out_dir/points.list" "$(printf '%s\n' "${ids[@]}")"

set_args() {   # the --set arguments of point i, one per line pair
  local p=${points[$1]} kv kvs
  for kv in "${fixed_sets[@]}"; do printf -- '--set\n%s\n' "$kv"; done
  IFS=$'\t' read -r -a kvs <<<"$p"   # no pathname expansion of the values
  for kv in "${kvs[@]}"; do printf -- '--set\n%s\n' "$kv"; done
}

point_hash() {   # point_hash I -> $REPLY: SHA-1 of point i's resolved scenario ("" if invalid)
  local args text
  mapfile -t args < <(set_args "$1")
  if text=$("$exe" check "$scenario" "${args[@]}" 2>/dev/null); then
    REPLY=$(printf '%s\n' "$text" | sha1sum | cut -c1-40)
  else
    REPLY=""
  fi
}

# ---- this run's points: the slice, minus those complete ---------------------------------------
todo=()
selected=()
for i in "${!points[@]}"; do
  ((i % slice_count == slice_index)) || continue
  selected+=("$i")
  id=${ids[i]}
  if [[ -f $out_dir/points/$id.h5 && -f $out_dir/points/$id.csv && -f $out_dir/points/$id.hash ]]; then
    point_hash "$i"
    if [[ -n $REPLY && $(cat "$out_dir/points/$id.hash") == "$REPLY" ]]; then
      echo "sweep.sh: reuse $id (complete)" >&2
      continue
    fi
    echo "sweep.sh: rerun $id (its scenario changed since it ran)" >&2
  elif [[ -f $out_dir/points/$id.h5 && -f $out_dir/points/$id.csv ]]; then
    echo "sweep.sh: rerun $id (no point hash: run by an earlier sweep.sh)" >&2
  fi
  todo+=("$i")
done

# Validate the first pending point before running any: a misspelt key or a bad fixed --set
# fails at once. (A value bad at one point only fails that point, with exit 2 at the end.)
if ((${#todo[@]})); then
  mapfile -t args < <(set_args "${todo[0]}")
  if ! msg=$("$exe" check "$scenario" "${args[@]}" 2>&1 >/dev/null); then
    die "point ${points[todo[0]]//$'\t'/,}: $msg"
  fi
fi

# ---- run, at most $jobs at a time -------------------------------------------------------------
run_point() {   # run_point I: run into temporary names, move into place on success
  local i=$1 id=${ids[$1]} dir="$out_dir/points"
  local tmp_h5="$dir/.$id.tmp.h5" tmp_csv="$dir/.$id.tmp.csv"
  local tmp_partial="$dir/.$id.tmp.partial.h5"   # where an interrupted run writes
  local tmp_hash="$dir/.$id.tmp.hash"
  rm -f "$tmp_h5" "$tmp_csv" "$tmp_partial" "$tmp_hash"
  local args
  mapfile -t args < <(set_args "$i")
  # formation-sim runs as a child of this subshell; on TERM (the sweep interrupted) pass the
  # signal on, wait for it and leave nothing in place. The trap is set before the child starts,
  # so a TERM can never leave a child running after the sweep has exited.
  local child="" rc=0
  trap '[[ -n $child ]] && { kill -TERM "$child" 2>/dev/null; wait "$child"; }
        rm -f "$tmp_h5" "$tmp_csv" "$tmp_partial" "$tmp_hash"; exit 143' TERM
  point_hash "$i"
  printf '%s\n' "$REPLY" >"$tmp_hash"
  "$exe" run "$scenario" "${args[@]}" -o "$tmp_h5" --quiet --summary-csv "$tmp_csv" \
      >"$dir/$id.log" 2>&1 &
  child=$!
  wait "$child" || rc=$?
  trap - TERM
  if ((rc == 0)); then
    # The hash last: a point interrupted between the moves is not complete (no or an old hash
    # of another scenario text would not match, and the files are rewritten).
    rm -f "$dir/$id.hash"
    mv -f "$tmp_h5" "$dir/$id.h5" && mv -f "$tmp_csv" "$dir/$id.csv" && mv -f "$tmp_hash" "$dir/$id.hash"
  else
    rm -f "$tmp_h5" "$tmp_csv" "$tmp_partial" "$tmp_hash"
    return "$rc"
  fi
}

fmt_time() { local s=$1; if ((s >= 3600)); then printf '%dh%02dm' $((s / 3600)) $((s % 3600 / 60));
             elif ((s >= 60)); then printf '%dm%02ds' $((s / 60)) $((s % 60)); else printf '%ds' "$s"; fi; }

total=${#selected[@]}
skipped=$((total - ${#todo[@]}))   # reused
done_count=$skipped                # reused + run successfully
failed=0
input_errors=0
now_ms() { local t=${EPOCHREALTIME//[.,]/}; echo $((10#$t / 1000)); }
start_ms=$(now_ms)
declare -A running=()   # pid -> point index
tty=0; [[ -t 2 ]] && tty=1

summary() {   # the last line: "12 points: 9 done (3 reused), 2 failed, 1 interrupted"
  local interrupted=$1 not_started=$((total - done_count - failed - $1))
  local line="$total points: $done_count done ($skipped reused), $failed failed, $interrupted interrupted"
  ((not_started > 0)) && line+=", $not_started not started"
  echo "sweep.sh: $line" >&2
}

progress() {   # done/total and the time left, from this invocation's throughput
  local ran=$((done_count + failed - skipped)) left=$((total - done_count - failed)) eta="?"
  if ((ran > 0)); then eta=$(fmt_time $(( ($(now_ms) - start_ms) * left / ran / 1000 ))); fi
  local line="sweep: $done_count/$total done, ${#running[@]} running, $failed failed, ~$eta left"
  if ((tty)); then printf '\r\033[K%s' "$line" >&2; else printf '%s%s\n' "$line" "${1:+ ($1)}" >&2; fi
}

stop() {
  trap '' INT TERM
  for pid in "${!running[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  for pid in "${!running[@]}"; do wait "$pid" 2>/dev/null || true; done
  local interrupted=${#running[@]}
  # Every point has ended: what an interrupted point left under its temporary names goes too
  # (a point's own trap removes them, but not when the signal came as it was being reaped).
  rm -f "$out_dir/points"/.*.tmp.h5 "$out_dir/points"/.*.tmp.csv "$out_dir/points"/.*.tmp.partial.h5 \
        "$out_dir/points"/.*.tmp.hash
  ((tty)) && echo >&2
  echo "sweep.sh: interrupted; rerun the same command to resume" >&2
  summary "$interrupted"
  exit 130
}
trap stop INT TERM

reap() {   # wait for one point to finish
  local pid rc=0
  wait -n -p pid "${!running[@]}" || rc=$?
  local i=${running[$pid]}
  unset "running[$pid]"
  if ((rc == 0)); then
    done_count=$((done_count + 1))
    progress "ran ${ids[i]}"
  else
    failed=$((failed + 1))
    ((rc == 2)) && input_errors=$((input_errors + 1))
    ((tty)) && echo >&2
    echo "sweep.sh: point ${points[i]//$'\t'/,} failed (exit $rc):" \
         "$(tail -n 3 "$out_dir/points/${ids[i]}.log")" >&2
    progress
  fi
}

((total)) && progress
for i in "${todo[@]}"; do
  while ((${#running[@]} >= jobs)); do reap; done
  run_point "$i" &
  running[$!]=$i
done
while ((${#running[@]})); do reap; done
trap - INT TERM
((tty && total)) && echo >&2

summary 0
if ((failed)); then
  echo "sweep.sh: $failed point(s) failed; see $out_dir/points/*.log, rerun to retry them" >&2
  ((input_errors)) && exit 2
  exit 3
fi

if [[ -n $slice ]]; then
  # Per-task table: this slice's points in point order.
  mkdir -p "$out_dir/tasks"
  task_csv="$out_dir/tasks/task-$slice_index-of-$slice_count.csv"
  tmp="$task_csv.tmp.$$"
  first=1
  : >"$tmp"
  for i in "${selected[@]}"; do
    csv="$out_dir/points/${ids[i]}.csv"
    if ((first)); then head -n 1 "$csv" >>"$tmp"; first=0; fi
    tail -n +2 "$csv" >>"$tmp"
  done
  mv -f "$tmp" "$task_csv"
  echo "$task_csv"
else
  merge_points "$out_dir"
fi
