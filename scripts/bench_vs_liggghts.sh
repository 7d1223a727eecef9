#!/usr/bin/env bash
# beltsim against LIGGGHTS on the same machine in one run (the box case of
# ../shared/bench/liggghts/in.box), then beltsim's 1 -> 2 thread speed-up.
#   1. LIGGGHTS (1 core) and beltsim (1 thread) side by side: same load for both.
#   2. beltsim on 1 thread, then on 2 threads, each alone.
# Prints the particle-steps/s of each timed block and the two ratios of issue 3.
# Needs Debian's liggghts (BELTSIM_WITH_LIGGGHTS=1 bash scripts/install-deps.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bench=${BELTSIM_LIGGGHTS_BENCH:-$root/../shared/bench/liggghts}
beltsim=$root/build/beltsim
[ -x "$beltsim" ] || bash "$root/scripts/build.sh"
[ -f "$bench/run-box.sh" ] || { echo "no $bench/run-box.sh (set BELTSIM_LIGGGHTS_BENCH)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

rate() { sed -n 's/.*: \([0-9.e+]*\) particle-steps\/s.*/\1/p' "$1" | tail -1; }
run_beltsim() { "$beltsim" bench box --set threads="$1" --output "$work/out$1_$2" 2>/dev/null |
                  tail -1 > "$work/beltsim_$1_$2.txt"; }

echo "side by side: LIGGGHTS 1 core and beltsim 1 thread" >&2
bash "$bench/run-box.sh" > "$work/liggghts.txt" &
run_beltsim 1 side
wait
echo "alone: beltsim 1 thread, then 2 threads" >&2
run_beltsim 1 alone
run_beltsim 2 alone

l=$(rate "$work/liggghts.txt"); b=$(rate "$work/beltsim_1_side.txt")
b1=$(rate "$work/beltsim_1_alone.txt"); b2=$(rate "$work/beltsim_2_alone.txt")
awk -v l="$l" -v b="$b" -v b1="$b1" -v b2="$b2" 'BEGIN{
  printf "LIGGGHTS 1 core (side by side)   %.3e particle-steps/s\n", l
  printf "beltsim 1 thread (side by side)  %.3e particle-steps/s   %.2fx LIGGGHTS (goal >= 1.5x)\n", b, b / l
  printf "beltsim 1 thread (alone)         %.3e particle-steps/s\n", b1
  printf "beltsim 2 threads (alone)        %.3e particle-steps/s   %.2fx 1 thread (goal >= 1.8x)\n", b2, b2 / b1 }'
