#!/usr/bin/env bash
# Issue 16's benchmark in one run, each case alone on the machine (the box case of
# ../shared/bench/liggghts/in.box):
#   1. beltsim on 2 MPI ranks x 1 thread,
#   2. beltsim on 1 rank x 2 threads,
#   3. LIGGGHTS on 2 MPI ranks.
# Prints the three rates in particle-steps/s, beltsim's halo fraction and communication time
# per step on 2 ranks, and the ratio 2 ranks / 2 threads (goal: within 10%).
# Usage: bench_ranks.sh [settle steps] [timed steps]   (default: in.box's 60000 and 20000)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bench=${BELTSIM_LIGGGHTS_BENCH:-$root/../shared/bench/liggghts}
beltsim=$root/build/beltsim
settle=${1:-60000}
timed=${2:-20000}
[ -x "$beltsim" ] || bash "$root/scripts/build.sh"
[ -f "$bench/run-box.sh" ] || { echo "no $bench/run-box.sh (set BELTSIM_LIGGGHTS_BENCH)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# OpenMPI refuses root unless told, and more ranks than cores unless oversubscribed.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1

run_beltsim() { # ranks threads
  mpirun -np "$1" "$beltsim" bench box --set threads="$2" --set "settle steps=$settle" \
    --set "timed steps=$timed" --output "$work/r$1t$2" --json 2>/dev/null | tail -1 > "$work/r$1t$2.json"
}
field() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$1" "$2"; }

echo "beltsim: 2 ranks x 1 thread" >&2
run_beltsim 2 1
echo "beltsim: 1 rank x 2 threads" >&2
run_beltsim 1 2
echo "LIGGGHTS: 2 ranks (in.box's own step counts)" >&2
bash "$bench/run-box.sh" 2 > "$work/liggghts.txt"

ranks=$(field "$work/r2t1.json" particle_steps_per_s)
threads=$(field "$work/r1t2.json" particle_steps_per_s)
liggghts=$(sed -n 's/.*: \([0-9.e+]*\) particle-steps\/s.*/\1/p' "$work/liggghts.txt" | tail -1)
halo=$(field "$work/r2t1.json" halo_fraction)
comm=$(field "$work/r2t1.json" communication_seconds_per_step)
python3 - "$ranks" "$threads" "$liggghts" "$halo" "$comm" <<'PY'
import sys
ranks, threads, liggghts, halo, comm = map(float, sys.argv[1:])
print(f"beltsim 2 ranks x 1 thread : {ranks:.3e} particle-steps/s")
print(f"beltsim 1 rank x 2 threads : {threads:.3e} particle-steps/s")
print(f"LIGGGHTS 2 ranks           : {liggghts:.3e} particle-steps/s")
print(f"2 ranks / 2 threads        : {ranks / threads:.3f} (goal >= 0.9)")
print(f"2 ranks / LIGGGHTS 2 ranks : {ranks / liggghts:.3f}")
print(f"halo fraction on 2 ranks   : {100 * halo:.1f}% ghosts per owned particle")
print(f"communication per step     : {1e6 * comm:.1f} us (mean over the ranks)")
PY
