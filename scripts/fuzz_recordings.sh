#!/usr/bin/env bash
# Fuzzes the recordings parsers with libFuzzer (clang, ASan + UBSan), then
# merges what was found into the minimised corpus kept in the repository
# (tests/recordings/fuzz/corpus/<parser>/, which recordings_fuzz_corpus_test replays).
#
#   bash scripts/fuzz_recordings.sh [SECONDS] [PARSER...]   # default: 600 s each, tekscan csv
#
# The fuzzers run one at a time under nice, so that they do not starve other builds.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-600}
shift || true
parsers=("$@")
[ ${#parsers[@]} -gt 0 ] || parsers=(tekscan csv)
command -v clang++ >/dev/null || { echo "fuzz_recordings: needs clang++ (apt-get install -y clang)" >&2; exit 1; }

build="$root/build-fuzz"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBELTSIM_FUZZ=ON >/dev/null
cmake --build "$build" --target recordings_fuzzers

for parser in "${parsers[@]}"; do
  fuzzer="$build/tests/recordings/fuzz/fuzz_$parser"
  corpus="$root/tests/recordings/fuzz/corpus/$parser"
  found="$build/fuzz-work/$parser"
  artifacts="$build/fuzz-artifacts/$parser"
  mkdir -p "$found" "$artifacts"
  echo "fuzz_recordings: $parser for $seconds s"
  # New inputs go to $found; the repository's corpus is only read here.
  nice -n 10 "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$artifacts/" -print_final_stats=1 "$found" "$corpus"
  # Keep only the inputs that add coverage, so that the corpus stays small.
  merged="$build/fuzz-merged/$parser"
  rm -rf "$merged" && mkdir -p "$merged"
  nice -n 10 "$fuzzer" -merge=1 "$merged" "$corpus" "$found"
  rm -f "$corpus"/* && cp "$merged"/* "$corpus"/
  echo "fuzz_recordings: $parser corpus $(ls "$corpus" | wc -l) files, $(cat "$corpus"/* | wc -c) bytes"
done
