#!/usr/bin/env bash
# Full-resolution rig runs for docs/validation.md (not part of CI): 5 mm sand, gravel and
# magnetite and 2-5 mm sand, 11 cycles each (the first discarded), plus the 10 mm sand case at
# the LIGGGHTS reference settings.  Hours on two cores; each run's summary.json and plots land in
# out/validate-rig/<case>/.  Usage: scripts/validate_rig.sh [CASE...]  (default: all)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
beltsim="$root/build/beltsim"
[ -x "$beltsim" ] || bash "$root/scripts/build.sh"
cases=("$@")
[ ${#cases[@]} -gt 0 ] || cases=(rig_default rig_river_sand_full rig_gravel_full rig_magnetite_full
                                 rig_river_sand_2-5mm_full)
out="$root/out/validate-rig"
mkdir -p "$out"
for c in "${cases[@]}"; do
  echo "== $c" >&2
  start=$(date +%s)
  "$beltsim" rig "$root/cases/$c.prm" --output "$out/$c" --json | tail -n 1 > "$out/$c.json"
  echo "$c: $(( $(date +%s) - start )) s" >&2
done
/usr/bin/python3 - "$out" "${cases[@]}" <<'PY'
import json, sys
out, cases = sys.argv[1], sys.argv[2:]
keys = ["particles", "bulk_density", "open_max_pressure_Pa", "open_mean_pressure_Pa",
        "kh_active_pressure_Pa", "closed_max_pressure_Pa", "closed_mean_pressure_Pa",
        "kh_passive_pressure_Pa", "closed_peak_distance_m", "seconds_per_cycle"]
print("| case | " + " | ".join(keys) + " | bottom open/closed | top open/closed |")
print("|---" * (len(keys) + 3) + "|")
for c in cases:
    s = json.load(open(f"{out}/{c}.json"))
    p = s["pads"]
    row = [f"{s[k]:.3g}" if isinstance(s[k], float) else str(s[k]) for k in keys]
    print(f"| {c} | " + " | ".join(row) + f" | {p['bottom']['open_mean_Pa']:.0f} / "
          f"{p['bottom']['closed_mean_Pa']:.0f} | {p['top']['open_mean_Pa']:.0f} / "
          f"{p['top']['closed_mean_Pa']:.0f} |")
PY
