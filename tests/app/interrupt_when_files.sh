#!/usr/bin/env bash
# interrupt_when_files.sh DIR COUNT command...: runs the command and presses Ctrl-C (SIGINT to
# it) once DIR holds COUNT files.  Exits with the command's status.
set -u
dir=$1 count=$2
shift 2
"$@" &
pid=$!
while kill -0 "$pid" 2>/dev/null; do
  if [ "$(find "$dir" -maxdepth 1 -name '*.run' 2>/dev/null | wc -l)" -ge "$count" ]; then
    kill -INT "$pid"
    break
  fi
  sleep 0.05
done
wait "$pid"
