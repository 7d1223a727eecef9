#!/usr/bin/env bash
# A short rig on 2 ranks with snapshots, then ParaView reads them (paraview_reads_rank_pieces.py).
#   paraview_reads_rank_pieces.sh BELTSIM MPIEXEC PVPYTHON SOURCE_DIR
set -euo pipefail
beltsim=$1 mpiexec=$2 pvpython=$3 source=$4
dir=$(mktemp -d rig_ranks_paraview.XXXXXX)
"$mpiexec" -np 2 "$beltsim" rig "$source/cases/rig_river_sand.prm" --set threads=1 \
  --set "fill/settle time=0.04" --set "fill/resettle time=0.02" --set rig/frequency=10 \
  --set measurement/cycles=1 --set "measurement/discarded cycles=0" \
  --set "output/snapshot interval=0.05" --json --output "$dir/run" > "$dir/stdout.txt"
"$pvpython" --force-offscreen-rendering "$source/tests/rig/paraview_reads_rank_pieces.py" "$dir/run" 0.01
rm -rf "$dir"
