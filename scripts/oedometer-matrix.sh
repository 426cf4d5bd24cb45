#!/usr/bin/env bash
# The paper's matrix of oedometer runs (Fig. 4 and 5: three stiffnesses, 2-4 seeds each), then the
# overlay of all finished runs. Re-running the script skips finished runs and continues interrupted
# ones from their checkpoint, so it can be stopped (Ctrl-C) and started again at any time.
#
#   scripts/oedometer-matrix.sh [OUT_DIR]          (default: runs/matrix)
#
# Environment: PRESETS (default "soft medium stiff"), SEEDS (default "1 2"), JOBS runs at a time
# (default 1), THREADS per run (default: 2 when JOBS=1, else 1), BALLAST (default build/release/apps/ballast).
# On this 2-core machine the whole default matrix takes about 2 x (5 + 15 + 40) minutes.
set -u
out=${1:-runs/matrix}
presets=${PRESETS:-soft medium stiff}
seeds=${SEEDS:-1 2}
jobs=${JOBS:-1}
if [ "$jobs" -gt 1 ]; then threads=${THREADS:-1}; else threads=${THREADS:-2}; fi
ballast=${BALLAST:-build/release/apps/ballast}
[ -x "$ballast" ] || { echo "oedometer-matrix: $ballast not found; build it first (cmake --build --preset release --target ballast)" >&2; exit 2; }
mkdir -p "$out"

one() {  # preset seed
  local dir="$out/$1-seed$2"
  if [ -f "$dir/summary.json" ]; then echo "$dir: done"; return 0; fi
  if [ -f "$dir/restart.ckpt" ]; then
    echo "$dir: continuing from its checkpoint"
    "$ballast" oedometer --restart "$dir/restart.ckpt" --out "$dir" --threads "$threads" 2>> "$dir.stderr"
  else
    echo "$dir: starting"
    "$ballast" oedometer --preset "$1" --seed "$2" --threads "$threads" --out "$dir" 2> "$dir.stderr"
  fi
  local rc=$?
  echo "$dir: exit code $rc"
  return $rc
}

status=0
trap 'echo "oedometer-matrix: interrupted; run the script again to continue" >&2; wait; exit 130' INT TERM
for p in $presets; do
  for s in $seeds; do
    while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || status=1; done
    one "$p" "$s" &
  done
done
while [ "$(jobs -rp | wc -l)" -gt 0 ]; do wait -n || status=1; done

finished=()
for d in "$out"/*-seed*/; do [ -f "$d/summary.json" ] && finished+=("${d%/}"); done
if [ "${#finished[@]}" -gt 0 ]; then
  "$ballast" plot "${finished[@]}" --out "$out" || status=1
fi
exit $status
