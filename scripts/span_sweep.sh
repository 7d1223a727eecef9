#!/usr/bin/env bash
# The bulk-solid flexure resistance against belt tension, idler spacing and belt speed, for
# docs/coupling.md (not part of CI): one coupled span per point, the other two quantities at the
# case's values.  Usage: scripts/span_sweep.sh [CASE.prm] [--set ...]...   (default: the CI case)
# Writes out/span-sweep/<variant>/ and out/span-sweep/flexure_resistance.png.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
beltsim="$root/build/beltsim"
[ -x "$beltsim" ] || bash "$root/scripts/build.sh"
case_file="${1:-$root/cases/span_river_sand_ci.prm}"
shift || true
out="$root/out/span-sweep"
mkdir -p "$out"
run() { # name, then --set arguments (later ones win: the base's first, the variant's last)
  local name=$1
  shift
  echo "== $name" >&2
  "$beltsim" span "$case_file" "$@" --output "$out/$name" --json | tail -n 1 >"$out/$name.json" ||
    echo "$name: not converged (exit $?), kept" >&2
}
for t in 5000 10000 20000; do run "tension_$t" "$@" --set "belt/tension=$t"; done
for a in 0.8 1.2 1.6; do run "spacing_$a" "$@" --set "span/idler spacing=$a"; done
for v in 1 2 4; do run "speed_$v" "$@" --set "belt/speed=$v"; done
/usr/bin/python3 "$root/output/plots/plot_span_sweep.py" "$out"
