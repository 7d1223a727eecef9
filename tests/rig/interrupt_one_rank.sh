#!/usr/bin/env bash
# interrupt_one_rank.sh FILE DELAY mpiexec ...: runs the mpiexec command line and, DELAY seconds
# after FILE appears, presses Ctrl-C on rank 1 alone (SIGINT to that process, not to mpiexec,
# which would turn it into SIGTERM for all).  Exits with mpiexec's status.
set -u
file=$1 delay=$2
shift 2
"$@" &
launcher=$!
while [ ! -e "$file" ] && kill -0 "$launcher" 2>/dev/null; do sleep 0.2; done
sleep "$delay"
for rank in $(pgrep -P "$launcher"); do
  if tr '\0' '\n' <"/proc/$rank/environ" 2>/dev/null | grep -qx 'OMPI_COMM_WORLD_RANK=1'; then
    kill -INT "$rank"
  fi
done
wait "$launcher"
