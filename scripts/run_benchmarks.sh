#!/usr/bin/env bash
# Runs every benchmark binary (bench_*) the workspace built, after the sourced devel/setup.bash.
# Each binary measures our implementation beside a straightforward reference in the same run.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$here/results/bench"
mkdir -p "$out"
shopt -s nullglob
found=0
for bin in "$here"/catkin_ws/devel/lib/*/bench_*; do
  [[ -x "$bin" ]] || continue
  found=1
  name="$(basename "$bin")"
  echo "== $name"
  (cd "$here" && "$bin" --benchmark_repetitions="${BENCH_REPETITIONS:-5}" --benchmark_report_aggregates_only=true \
      --benchmark_out="$out/$name.json" --benchmark_out_format=json) | tee "$out/$name.txt"
done
[[ $found -eq 1 ]] || { echo "no bench_* binaries were built" >&2; exit 1; }
