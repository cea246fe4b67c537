#!/usr/bin/env bash
# Live-mission benchmark (the station issue's figures), simulator included, on this machine:
#   scripts/mission_bench.sh office   4 robots on the office world for 300 simulated s at
#                                     time-scale 5: coverage, precision, per-robot RMSE
#   scripts/mission_bench.sh scale    the large world at time-scale 1 and 2 with 8-32 robots:
#                                     max SLAM lag, late and dropped scans, CPU of each process;
#                                     the largest team that keeps every SLAM thread under 1 s
#   scripts/mission_bench.sh viewers  32 robots on the large world at time-scale 1, three ways:
#                                     --web off, the page served with no viewer, and two
#                                     viewers (build/benchmarks/web_viewers) watching throughout
# Every run is a `manifold sim` and a `manifold mission` on 127.0.0.1 (ephemeral port), scored
# against the simulator's --truth-out. Needs a Release build in build/ (scripts/setup.sh).
#   scripts/mission_bench.sh office|scale|viewers [out=out/mission-bench] [scale_seconds=60]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
what="${1:-office}"
out="${2:-$root/out/mission-bench}"
scale_s="${3:-60}"
bin="$root/build/app/manifold"
[ -x "$bin" ] || { echo "mission_bench: $bin missing: run scripts/setup.sh first" >&2; exit 2; }
mkdir -p "$out"

# run NAME WORLD ROBOTS DURATION TIME_SCALE -> leaves $out/NAME/{out,truth,*.time}; the mission
# gets $web_args (default: none, the mission's own web default), and with viewers=N that many
# web_viewers watch its page ($web_port) for the whole mission.
web_args=()
viewers=0
web_port=0
run() {
  local name="$1" world="$2" robots="$3" duration="$4" ts="$5" d="$out/$1"
  rm -rf "$d"; mkdir -p "$d"
  /usr/bin/time -f "%U %S %e" -o "$d/sim.time" "$bin" --log-level warn sim --world "$world" \
    --port 0 --port-file "$d/port" --time-scale "$ts" --truth-out "$d/truth" >"$d/sim.log" 2>&1 &
  local sim=$!
  for _ in $(seq 500); do [ -s "$d/port" ] && break; sleep 0.02; done
  [ -s "$d/port" ] || { echo "mission_bench: the simulator did not start ($d/sim.log)" >&2; exit 1; }
  local watch=
  if [ "$viewers" -gt 0 ]; then
    "$root/build/benchmarks/web_viewers" "$web_port" "$viewers" "$((duration + 60))" \
      >"$d/viewers.log" 2>&1 &
    watch=$!
  fi
  /usr/bin/time -f "%U %S %e" -o "$d/mission.time" "$bin" mission \
    --server "127.0.0.1:$(cat "$d/port")" --robots "$robots" --duration "$duration" \
    --out "$d/out" "${web_args[@]}" >"$d/mission.log" 2>&1 ||
    echo "mission_bench: $name failed ($d/mission.log)" >&2
  [ -z "$watch" ] || wait "$watch" || echo "mission_bench: $name: a viewer failed" >&2
  pkill -INT -P "$sim" || true  # GNU time ignores SIGINT: stop the simulator under it
  wait "$sim" || true
}

# row NAME COLUMN1 ROBOTS: one line of the scale tables from $out/NAME
row() {
  local s="$out/$1/out/summary.yaml"
  [ -f "$s" ] || { echo "$2 $3: no summary (see $out/$1/mission.log)"; return; }
  local lag late dropped scans
  lag=$(awk '/^max_lag_s:/ {print $2}' "$s")
  late=$(grep -o 'late_scans: [0-9]*' "$s" | awk '{n += $2} END {print n + 0}')
  dropped=$(grep -o 'scans_dropped: [0-9]*' "$s" | awk '{n += $2} END {print n + 0}')
  scans=$(grep -o ' scans: [0-9]*' "$s" | awk '{n += $2} END {print n + 0}')
  printf '%-9s %-6s %-9s %-10s %-10s %-8s %-12s %-10s\n' "$2" "$3" "$lag" "$late" "$dropped" \
    "$scans" "$(cpu "$out/$1/mission.time")" "$(cpu "$out/$1/sim.time")"
}

cpu() { awk '{printf "%.0f%%", 100 * ($1 + $2) / $3}' "$1"; }  # share of one core

case "$what" in
  office)
    world="$root/maps/office/world.yaml"
    run office "$world" 4 300 5
    d="$out/office"
    "$bin" eval map --map "$d/out/map.yaml" --world "$world"
    "$bin" eval trajectory --trajectories "$d/out/trajectories" --truth "$d/truth" || true
    echo "station CPU $(cpu "$d/mission.time") of one core, simulator $(cpu "$d/sim.time")"
    ;;
  scale)
    world="$root/maps/large/world.yaml"
    printf '%-6s %-6s %-9s %-10s %-10s %-8s %-12s %-10s\n' scale robots max_lag_s late_scans \
      dropped scans station_cpu sim_cpu
    for ts in 1 2; do
      for robots in 8 16 24 32; do
        run "scale-$ts-$robots" "$world" "$robots" "$scale_s" "$ts"
        row "scale-$ts-$robots" "$ts" "$robots"
      done
    done
    ;;
  viewers)
    world="$root/maps/large/world.yaml"
    [ -x "$root/build/benchmarks/web_viewers" ] ||
      { echo "mission_bench: build/benchmarks/web_viewers missing (build it)" >&2; exit 2; }
    printf '%-9s %-6s %-9s %-10s %-10s %-8s %-12s %-10s\n' web robots max_lag_s late_scans \
      dropped scans station_cpu sim_cpu
    web_args=(--web off)
    run viewers-off "$world" 32 "$scale_s" 1 && row viewers-off off 32
    web_port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
    web_args=(--web "127.0.0.1:$web_port")
    run viewers-0 "$world" 32 "$scale_s" 1 && row viewers-0 "0 viewers" 32
    web_port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
    web_args=(--web "127.0.0.1:$web_port")
    viewers=2
    run viewers-2 "$world" 32 "$scale_s" 1 && row viewers-2 "2 viewers" 32
    cat "$out/viewers-2/viewers.log"
    ;;
  *) echo "usage: $0 office|scale|viewers [out] [scale_seconds]" >&2; exit 2 ;;
esac
