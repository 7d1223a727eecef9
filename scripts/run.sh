#!/usr/bin/env bash
# Quick start 1: install, build, and run the main job on the embedded default
# case.  Extra arguments go to beltsim, e.g. --output DIR or --set "a/b=c".
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/build.sh"
cd "$root"
exec "$root/build/beltsim" rig "$root/cases/rig_default.prm" "$@"
