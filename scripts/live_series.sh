#!/usr/bin/env bash
# The live SLAM over seeds: `manifold demo --seed N` (simulator + 4-robot mission + scoring, 300
# simulated seconds, time-scale 5 unless given) for each seed, then one table: map precision,
# worst robot RMSE, victims' and tags' RMS per run, with the mean and the worst over the runs.
#   scripts/live_series.sh [first-seed] [last-seed] [extra demo arguments ...]
#   e.g. scripts/live_series.sh 1 10; scripts/live_series.sh 1 3 --world maps/large/world.yaml --robots 8
# Outputs in ${MANIFOLD_SERIES_OUT:-out/series}/seed-N/. Needs build/app/manifold (or MANIFOLD_BIN,
# e.g. another build to compare with, on the same seeds).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
first="${1:-1}"; last="${2:-10}"; shift 2 || shift $#
out="${MANIFOLD_SERIES_OUT:-$root/out/series}"
bin="${MANIFOLD_BIN:-$root/build/app/manifold}"
mkdir -p "$out"
[ -x "$bin" ] || { echo "live_series: $bin is absent (cmake --build build --target manifold)" >&2; exit 2; }
cd "$root"
printf '%-6s %9s %10s %11s %9s %8s\n' seed precision worst_rmse victims_rms tags_rms coverage
for s in $(seq "$first" "$last"); do
  dir="$out/seed-$s"
  if ! "$bin" --log-level warn demo --seed "$s" --out "$dir" --web off "$@" > "$dir.log" 2>&1; then
    echo "seed $s: demo failed, see $dir.log"; continue
  fi
  awk -v s="$s" -F': ' '
    /^precision:/ {p=$2} /^worst_trajectory_rmse_m:/ {w=$2} /^victims_rms_m:/ {v=$2}
    /^tags_rms_m:/ {t=$2} /^coverage:/ {c=$2}
    END {if (v == "null") v = "-"; if (t == "null") t = "-"  # none found: no figure
         printf "%-6s %9s %10s %11s %9s %8s\n", s, p, w, v, t, c}' "$dir/score.yaml"
done | tee "$out.table"
# Landmark columns average over the runs that found some ("-" where none of the runs did).
awk 'function f(x, k) {return k ? sprintf("%.4f", x) : "-"}
     NR>0 && $2 ~ /^[0-9.]+$/ {n++; p+=$2; w+=$3; if (n==1 || $2<pmin) pmin=$2; if ($3>wmax) wmax=$3
       if ($4 ~ /^[0-9.]+$/) {nv++; v+=$4; if ($4>vmax) vmax=$4}
       if ($5 ~ /^[0-9.]+$/) {nt++; t+=$5; if ($5>tmax) tmax=$5}}
     END {if (n) {printf "mean   %9.4f %10.4f %11s %9s   (%d runs)\n", p/n, w/n, f(nv ? v/nv : 0, nv), f(nt ? t/nt : 0, nt), n;
                  printf "worst  %9.4f %10.4f %11s %9s\n", pmin, wmax, f(vmax, nv), f(tmax, nt)}}' "$out.table"
