#!/usr/bin/env bash
# How the SLAM's figures move with its settings: tests/benchmarks/slam_log_benchmark (aligned ATE
# against the GMapping poses, components, closures and false closures of every keyframe log;
# MIT CSAIL relations without and with loop closing) once with the defaults, then once per
# variant, each variant a few keys over config/slam.yaml's defaults.
#   scripts/slam_sweep.sh [VARIANT ...]
#   VARIANT = NAME=KEY:VALUE[,KEY:VALUE...], KEY a dotted path of config/slam.yaml, e.g.
#   scripts/slam_sweep.sh gate=slam.odometry_gate.translation_m:0.15 \
#     gap3=loop_closure.proximity_min_node_gap:3 keep=slam.degenerate_keeps_prediction:true
# Runs: SWEEP_RUNS (default 1: the accuracy is deterministic; use 3 for speed). Logs: those of
# scripts/bench.sh in ../shared/datasets (skipped, saying so, where absent). Outputs, and each
# variant's YAML, in ${SWEEP_OUT:-out/sweep}. Needs build/benchmarks/slam_log_benchmark.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
data="$root/../shared/datasets"
bench="$root/build/benchmarks/slam_log_benchmark"
out="${SWEEP_OUT:-$root/out/sweep}"
runs="${SWEEP_RUNS:-1}"
[ -x "$bench" ] || { echo "slam_sweep: $bench is absent (cmake --build build --target slam_log_benchmark)" >&2; exit 2; }
[ -d "$data" ] || { echo "slam_sweep: skipped: $data is absent"; exit 0; }
logs=("$data/intel/intel-corrected.log.gz" "$data/aces/aces-corrected.log.gz"
      "$data/gfs-corrected/acapulco-corrected.log.gz" "$data/gfs-corrected/fhw-corrected.log.gz"
      "$data/gfs-corrected/seattle-corrected.log.gz"
      "$data/mit-csail/mit-csail.clf:$data/mit-csail/mit-csail.relations")
mkdir -p "$out"

# KEY:VALUE pairs (comma-separated) -> nested YAML on stdout (keys sorted, shared parents once).
to_yaml() {
  tr ',' '\n' <<<"$1" | sort | awk -F: '
    NF < 2 { print "slam_sweep: " $0 ": expected KEY:VALUE" > "/dev/stderr"; exit 2 }
    { n = split($1, part, "."); value = substr($0, length($1) + 2)
      same = 0; while (same < n - 1 && same < pn && part[same + 1] == prev[same + 1]) same++
      for (i = same + 1; i <= n; i++) {
        pad = sprintf("%" (2 * (i - 1)) "s", "")
        if (i < n) print pad part[i] ":"; else print pad part[i] ": " value
      }
      pn = n - 1; for (i = 1; i <= n; i++) prev[i] = part[i] }'
}

run() {  # NAME [CONFIG]
  local name="$1" config=()
  [ -n "${2:-}" ] && config=(--config "$2")
  echo "== $name"
  "$bench" --runs "$runs" --list-false --out "$out/$name" "${config[@]}" "${logs[@]}"
}

run defaults
for variant in "$@"; do
  name="${variant%%=*}"
  [ "$name" != "$variant" ] || { echo "slam_sweep: $variant: expected NAME=KEY:VALUE[,...]" >&2; exit 2; }
  yaml="$out/$name.yaml"
  to_yaml "${variant#*=}" >"$yaml"
  run "$name" "$yaml"
done
