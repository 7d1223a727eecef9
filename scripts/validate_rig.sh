#!/usr/bin/env bash
# Full-resolution rig runs for docs/validation.md (not part of CI): 5 mm sand, gravel and
# magnetite and 2-5 mm sand, 11 cycles each (the first discarded), plus the 10 mm sand case at
# the LIGGGHTS reference settings.  Hours on two cores; each run's summary.json and plots land in
# out/validate-rig/<case>/.  Prints a table of the runs and the paper findings each run did not
# meet, and exits with 1 if there is one.
# Usage: scripts/validate_rig.sh [--no-run] [CASE...]  (default: all cases)
#   --no-run  judge the summaries of an earlier run (out/validate-rig/<case>.json), run nothing
# Extra `beltsim rig` arguments for every run: VALIDATE_RIG_ARGS (e.g. "--set threads=1").
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
beltsim="$root/build/beltsim"
run=1
if [ "${1:-}" = "--no-run" ]; then
  run=0
  shift
fi
cases=("$@")
[ ${#cases[@]} -gt 0 ] || cases=(rig_default rig_river_sand_full rig_gravel_full rig_magnetite_full
                                 rig_river_sand_2-5mm_full)
out="${VALIDATE_RIG_OUT:-$root/out/validate-rig}"
mkdir -p "$out"
if [ $run = 1 ]; then
  [ -x "$beltsim" ] || bash "$root/scripts/build.sh"
  for c in "${cases[@]}"; do
    echo "== $c" >&2
    start=$(date +%s)
    # shellcheck disable=SC2086  # the extra arguments are meant to split
    "$beltsim" rig "$root/cases/$c.prm" --output "$out/$c" --json ${VALIDATE_RIG_ARGS:-} |
      tail -n 1 > "$out/$c.json"
    echo "$c: $(( $(date +%s) - start )) s" >&2
  done
fi
/usr/bin/python3 - "$out" "${cases[@]}" <<'PY'
import json, sys
out, cases = sys.argv[1], sys.argv[2:]
keys = ["particles", "bulk_density", "open_max_pressure_Pa", "open_mean_pressure_Pa",
        "kh_active_pressure_Pa", "closed_max_pressure_Pa", "closed_mean_pressure_Pa",
        "kh_passive_pressure_Pa", "closed_peak_distance_m", "seconds_per_cycle"]
print("| case | " + " | ".join(keys) + " | bottom open/closed | top open/closed |")
print("|---" * (len(keys) + 3) + "|")
unmet = []
for c in cases:
    s = json.load(open(f"{out}/{c}.json"))
    p = s["pads"]
    row = [f"{s[k]:.3g}" if isinstance(s[k], float) else str(s[k]) for k in keys]
    print(f"| {c} | " + " | ".join(row) + f" | {p['bottom']['open_mean_Pa']:.0f} / "
          f"{p['bottom']['closed_mean_Pa']:.0f} | {p['top']['open_mean_Pa']:.0f} / "
          f"{p['top']['closed_mean_Pa']:.0f} |")
    if s.get("interrupted", False):
        unmet.append(f"{c}: the run was interrupted")
    for f in s["findings"]:
        unit = "" if f["unit"] == "1" else " " + f["unit"]
        if not f["met"]:
            unmet.append(f"{c}: {f['name']}: {f['value']:.4g}{unit} (the paper: {f['low']:.4g} "
                         f"to {f['high']:.4g}{unit})")
if unmet:
    print(f"\n{len(unmet)} paper findings not met:")
    print("\n".join("  " + u for u in unmet))
    sys.exit(1)
print("\nevery paper finding met")
PY
