#!/usr/bin/env bash
# The judges' export on a 300 s office mission (issue 14 target: <= 2 s, <= 500 MB): runs
# `manifold demo` (office world, 4 robots, 300 s; its simulator truth beside the outputs), then
# build/benchmarks/export_benchmark on its folder, which writes the bundle, prints the time of
# each step and the peak memory, and scores the victims, tags and cleared layer against the truth.
#   scripts/export_bench.sh [OUT_DIR=out/export-bench] [REPEATS=5]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$root/out/export-bench}"
mkdir -p "$out"
repeats="${2:-5}"
cmake --build "$root/build" -j "${MANIFOLD_JOBS:-2}" --target manifold export_benchmark >/dev/null
"$root/build/app/manifold" demo --out "$out/mission" >"$out.demo.log" 2>&1 || {
  echo "export_bench: manifold demo failed, see $out.demo.log" >&2
  exit 1
}
"$root/build/benchmarks/export_benchmark" "$out/mission" "$out/report" "$repeats" \
  "$root/maps/office/world.yaml"
