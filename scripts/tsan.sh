#!/usr/bin/env bash
# The threading tests under ThreadSanitizer (CI runs this after the full suites): the graph's
# concurrent writers and snapshot readers, the client connection, the simulator server, and the
# live missions (a connection thread and a SLAM thread per robot, the control loop, autosaves).
# Builds only those test programs into build-thread/ and runs each; any ThreadSanitizer report
# fails it, and so does a failed assertion (no second chance). The live missions run their
# simulator MANIFOLD_TEST_SLOWDOWN (default here 4) times slower than in the Release suite, so
# that the slowed SLAM threads keep up as they do there (tests/station/sim_fixture.h).
#   scripts/tsan.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
dir="$root/build-thread"
tests=(graph/graph_test usarsim_client/usarsim_client_test usarsim_client/usarsim_client_sim_test
       sim_server/sim_server_test station/station_mission_test)
"$root/scripts/setup.sh" --no-build
cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMANIFOLD_SANITIZE=thread \
  -DMANIFOLD_BUILD_BENCHMARKS=OFF >/dev/null
targets=()
for t in "${tests[@]}"; do targets+=(--target "$(basename "$t")"); done
cmake --build "$dir" -j "${MANIFOLD_JOBS:-$(nproc)}" "${targets[@]}"
export MANIFOLD_TEST_SLOWDOWN="${MANIFOLD_TEST_SLOWDOWN:-4}"
export TSAN_OPTIONS="${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1:exitcode=66:suppressions=$root/scripts/tsan.supp}"
cd "$root"  # the tests read maps/ relative to the source tree, like ctest runs them
status=0
for t in "${tests[@]}"; do
  echo "== tsan: $t"
  code=0
  "$dir/tests/$t" --gtest_brief=1 || code=$?
  if [ "$code" -ne 0 ]; then
    [ "$code" -eq 66 ] && echo "== tsan: $t: ThreadSanitizer report"
    status=1
  fi
done
exit "$status"
