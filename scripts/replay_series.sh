#!/usr/bin/env bash
# The SLAM alone on the inputs of a live series: replays every seed-N/session.log that
# scripts/live_series.sh left in SERIES (with --config CONFIG when given, else the live settings)
# and scores each replay as the series scored its run: map precision against the run's world
# (its score.yaml), worst robot RMSE against its truth/. One table with the mean and the worst.
# Deterministic, so two settings compare on the same inputs without the run-to-run spread of
# live missions.
#   scripts/replay_series.sh SERIES [CONFIG]
#   e.g. scripts/live_series.sh 1 10; scripts/replay_series.sh out/series my-variant.yaml
# Outputs in ${MANIFOLD_REPLAY_OUT:-SERIES-replayed}/seed-N/. Needs build/app/manifold (or
# MANIFOLD_BIN).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
series="${1:?usage: scripts/replay_series.sh SERIES [CONFIG]}"
config=()
[ -n "${2:-}" ] && config=(--config "$2")
bin="${MANIFOLD_BIN:-$root/build/app/manifold}"
out="${MANIFOLD_REPLAY_OUT:-${series%/}-replayed}"
[ -x "$bin" ] || { echo "replay_series: $bin is absent (cmake --build build --target manifold)" >&2; exit 2; }
[ -d "$series" ] || { echo "replay_series: $series is not a folder" >&2; exit 2; }
mkdir -p "$out"
cd "$root"
printf '%-6s %9s %10s\n' seed precision worst_rmse
for run in "$series"/seed-*/; do
  run="${run%/}"; seed="${run##*-}"; dir="$out/seed-$seed"
  [ -f "$run/session.log" ] || continue
  world=$(awk -F'"' '/^world:/ {print $2}' "$run/score.yaml" 2>/dev/null || true)
  [ -n "$world" ] || { echo "seed $seed: no world in $run/score.yaml"; continue; }
  if ! "$bin" --log-level warn replay "$run/session.log" --out "$dir" "${config[@]}" > "$dir.log" 2>&1; then
    echo "seed $seed: replay failed, see $dir.log"; continue
  fi
  p=$("$bin" eval map --map "$dir/map.yaml" --world "$world" 2>&1 | awk '/^precision/ {print $2}')
  w=$("$bin" eval trajectory --trajectories "$dir/trajectories" --truth "$run/truth" 2>&1 |
      awk '/^worst/ {print $4}')
  printf '%-6s %9s %10s\n' "$seed" "$p" "$w"
done | sort -n | tee "$out.table"
awk '$2 ~ /^[0-9.]+$/ {n++; p+=$2; w+=$3; if (n==1 || $2<pmin) pmin=$2; if ($3>wmax) wmax=$3}
     END {if (n) {printf "mean   %9.4f %10.4f   (%d replays)\n", p/n, w/n, n;
                  printf "worst  %9.4f %10.4f\n", pmin, wmax}}' "$out.table"
