#!/usr/bin/env bash
# SLAM benchmark table on the public logs in ../shared/datasets (skipped, saying why, when
# absent): accuracy (Kümmerle relations on MIT CSAIL; agreement with GMapping-corrected poses
# on Intel and ACES with the default settings and either motion prior; MIT CSAIL without and
# with loop closing) and speed (real-time factor of
# the whole replay incl. map export, median of N runs); then the defaults' table of every
# keyframe log and MIT CSAIL, and the keyframe logs again with every other scan dropped (about
# 2 m steps). Needs a Release build in build/
# (scripts/setup.sh).
#   scripts/bench.sh [runs=3] [out=out/bench]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
runs="${1:-3}"
out="${2:-$root/out/bench}"
bin="$root/build/app/manifold"
data="$root/../shared/datasets"
[ -x "$bin" ] || { echo "bench: $bin missing: run scripts/setup.sh first" >&2; exit 2; }
[ -d "$data" ] || { echo "bench: skipped: $data is absent"; exit 0; }
mkdir -p "$out"

median() { sort -n | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }

# The SLAM core issue's MIT CSAIL figure is "no loop closing yet": a config that turns it off.
nolc="$out/no-loop-closing.yaml"
printf 'loop_closure:\n  enabled: false\n' >"$nolc"

# replay LOG NAME PRIOR [CONFIG] -> prints "wall_s rtf" medians, leaves outputs in $out/NAME-PRIOR
replay() {
  local log="$1" name="$2" prior="$3" config=() dir="$out/$2-$3" walls=()
  [ -n "${4:-}" ] && config=(--config "$4")
  for _ in $(seq "$runs"); do
    rm -rf "$dir"
    "$bin" --log-level warn replay "$log" --out "$dir" --motion-prior "$prior" "${config[@]}" >/dev/null
    walls+=("$(awk '/^wall_time_s:/ {print $2}' "$dir/summary.yaml")")
  done
  local wall dur
  wall=$(printf '%s\n' "${walls[@]}" | median)
  dur=$(awk '/^data_duration_s:/ {print $2}' "$dir/summary.yaml")
  echo "$wall $(awk -v d="$dur" -v w="$wall" 'BEGIN {printf "%.0f", d / w}')"
}

printf '%-34s %-25s %10s %8s %9s %s\n' "log" "motion prior" "wall (s)" "x real" "nodes" "accuracy"
csail="$data/mit-csail/mit-csail.clf"
if [ -f "$csail" ]; then
  for variant in none constant_velocity odometry constant_velocity+lc odometry+lc; do
    prior="${variant%+lc}"
    if [ "$variant" = "$prior" ]; then cfg="$nolc"; label="$prior"; else cfg=""; label="$prior, loops"; fi
    read -r wall rtf < <(replay "$csail" csail "$prior" "$cfg")
    acc=$("$bin" eval relations --relations "$data/mit-csail/mit-csail.relations" \
          --trajectory "$out/csail-$prior/trajectory.tum" |
          awk '/abs trans/ {t=$5" +/- "$7} /abs rot/ {r=$5" +/- "$7} END {print "trans " t " m, rot " r " deg (Kummerle)"}')
    nodes=$(awk '/^nodes:/ {print $2}' "$out/csail-$prior/summary.yaml")
    printf '%-34s %-25s %10s %8s %9s %s\n' "mit-csail.clf (1988 scans)" "$label" "$wall" "$rtf" "$nodes" "$acc"
  done
else
  echo "mit-csail: skipped: $csail is absent"
fi
for name in intel aces; do
  log="$data/$name/$name-corrected.log.gz"
  if [ ! -f "$log" ]; then echo "$name: skipped: $log is absent"; continue; fi
  for prior in constant_velocity odometry; do
    cfg="" label="$prior" run="$name"
    read -r wall rtf < <(replay "$log" "$run" "$prior" "$cfg")  # outputs in $out/$run-$prior
    acc=$("$bin" eval poses --trajectory "$out/$run-$prior/trajectory.tum" --reference "$log" --align |
          awk '/^aligned/ {$1=""; print "aligned" $0; exit}')
    nodes=$(awk '/^nodes:/ {print $2}' "$out/$run-$prior/summary.yaml")
    comps=$(awk '/^components:/ {print $2}' "$out/$run-$prior/summary.yaml")
    printf '%-34s %-25s %10s %8s %9s %s, %s component(s)\n' "$name-corrected (gfs keyframes)" "$label" "$wall" "$rtf" "$nodes" "$acc" "$comps"
  done
done

# The defaults only, every public keyframe log and MIT CSAIL: aligned ATE against the GMapping
# poses, components, accepted loop closures and how many are > 0.3 m off the reference's
# relative pose, and the map's sharpness against the reference's (cells hit, ours over theirs:
# whole log and per 20 scans); CSAIL relations without and with loop closing
# (tests/benchmarks/slam_log_benchmark.cpp).
table="$root/build/benchmarks/slam_log_benchmark"
if [ -x "$table" ]; then
  echo
  "$table" --runs "$runs" --out "$out/table" \
    "$data/intel/intel-corrected.log.gz" "$data/aces/aces-corrected.log.gz" \
    "$data/gfs-corrected/acapulco-corrected.log.gz" "$data/gfs-corrected/fhw-corrected.log.gz" \
    "$data/gfs-corrected/seattle-corrected.log.gz" \
    "$data/mit-csail/mit-csail.clf:$data/mit-csail/mit-csail.relations"
else
  echo "slam_log_benchmark: skipped: $table is absent (cmake --build build --target slam_log_benchmark)"
fi

# The same keyframe logs with every other scan dropped (about 2 m between scans, as sparser
# logs of the family have): a check of the front end beyond the spacing it was built on. A
# dropped FLASER takes the ODOM record after it along (GMapping's reset to the dropped scan's
# corrected pose), so the odometry between the scans kept stays raw.
if [ -x "$table" ]; then
  sparse="$out/every-other-scan"; mkdir -p "$sparse"; logs=()
  for log in "$data/intel/intel-corrected.log.gz" "$data/aces/aces-corrected.log.gz" \
             "$data/gfs-corrected/acapulco-corrected.log.gz" \
             "$data/gfs-corrected/fhw-corrected.log.gz" "$data/gfs-corrected/seattle-corrected.log.gz"; do
    [ -f "$log" ] || continue
    name=$(basename "$log" -corrected.log.gz)
    gzip -dc "$log" | awk '/^FLASER/ {k++; if (k % 2 == 0) {drop = 1; next} drop = 0}
                            /^ODOM/ && drop {drop = 0; next} {print}' | gzip > "$sparse/$name-every2.log.gz"
    logs+=("$sparse/$name-every2.log.gz")
  done
  echo
  echo "every other scan (about 2 m steps):"
  [ ${#logs[@]} -gt 0 ] && "$table" --runs 1 --out "$sparse/table" "${logs[@]}"
fi
