#!/bin/bash
# Goal 5's two-thread efficiency on steady runs: the 241-grain packing (4000 steps after 50) and the
# 24 100-grain bed (100 steps after 6), each on one thread and on two in separate processes, with the
# host's core-to-core round trip measured right after each run (bench_mpi_bed's last column).
#   bench/parallel/threads_steady.sh ROUNDS PAUSE_SECONDS OUT.csv [STOP_PATTERN]
# STOP_PATTERN: processes (pkill -f) stopped with SIGSTOP during each round and continued after it;
# write it so that it does not match itself (this script's own command line), e.g. "[b]allast-run".
set -euo pipefail
rounds=$1 pause=$2 out=$3 stop=${4:-}
bin=$(dirname "$0")/../../build/release/bench/parallel/bench_mpi_bed
echo "round,utc,$("$bin" -h)" > "$out"
for ((r = 1; r <= rounds; ++r)); do
  [ -n "$stop" ] && pkill -STOP -f "$stop" || true
  for args in "1 1 50 4000" "1 2 50 4000" "10 1 6 100" "10 2 6 100"; do
    # shellcheck disable=SC2086
    echo "$r,$(date -u +%T),$("$bin" $args | tail -1)" >> "$out"
  done
  [ -n "$stop" ] && pkill -CONT -f "$stop" || true
  [ "$r" -lt "$rounds" ] && sleep "$pause"
done
