#!/usr/bin/env bash
# Quick start 2: install, build, and run the whole test suite through ctest.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/build.sh"
ctest --test-dir "$root/build" -j "$(nproc)" --output-on-failure
