#!/usr/bin/env bash
# The station's peak memory on issue 13's hostile-server cases (a benchmark, not a test): runs
# each case of tests/station/hostile_server_test.cpp (a real mission against the tests' scripted
# hostile server, then the replay of its session log) as a process of its own under
# /usr/bin/time and prints its peak RSS (the fake server lives in the same process: its lines are
# made per tick, a few MB at most). Longer missions than the test's, and the 31k-beam flood at
# FLOOD lines per 50 ms tick (each 62.9 KB: 40 is about 50 MB/s into the station; the issue saw
# the station grow 40 MB/s on such a flood). The issue's target: under 2 GB on any input.
#   scripts/hostile_rss.sh [SIM_SECONDS=20] [FLOOD=40]
# Builds build/tests/station/station_hostile_server_test (Release) if needed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
duration="${1:-20}"
flood="${2:-40}"
bin="$root/build/tests/station/station_hostile_server_test"
if [ ! -x "$bin" ]; then
  cmake --build "$root/build" -j "${MANIFOLD_JOBS:-2}" --target station_hostile_server_test
fi
cd "$root"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
cases=$("$bin" --gtest_list_tests | awk '/^  /{print $1}')
printf "hostile cases, %s sim s each (server at 2 sim s per wall s), flood %s lines/tick\n" \
  "$duration" "$flood"
printf "%-44s %12s %8s %s\n" "case" "peak_rss_mb" "wall_s" "result"
for c in $cases; do
  name="${c##*/}"
  code=0
  MANIFOLD_HOSTILE_DURATION_S="$duration" MANIFOLD_HOSTILE_FLOOD="$flood" \
    /usr/bin/time -f "%M %e" -o "$out/time" \
    "$bin" --gtest_filter="*/$name" --gtest_brief=1 >"$out/log" 2>&1 || code=$?
  read -r rss_kb wall < <(tail -1 "$out/time") || { rss_kb=0; wall=0; }
  result=$([ "$code" -eq 0 ] && echo ok || echo "FAILED (rc $code)")
  printf "%-44s %12.1f %8s %s\n" "$name" "$(echo "$rss_kb / 1024" | bc -l)" "$wall" "$result"
done
