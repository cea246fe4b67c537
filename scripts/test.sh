#!/usr/bin/env bash
# Sets up (packages + Release build in build/) and runs every test with ctest.
#   scripts/test.sh [--sanitize address,undefined|thread] [ctest args...]
# Exits non-zero when any test fails.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="$root/build"
setup_args=()
if [ "${1:-}" = "--sanitize" ]; then
  san="$2"; shift 2
  build_dir="$root/build-${san//,/-}"
  # A sanitizer slows every thread: the live-mission tests run their simulator that many times
  # slower (tests/station/sim_fixture.h), so their SLAM keeps up as in Release.
  export MANIFOLD_TEST_SLOWDOWN="${MANIFOLD_TEST_SLOWDOWN:-$([ "$san" = thread ] && echo 4 || echo 2)}"
  setup_args=(--build-dir "$build_dir" --build-type RelWithDebInfo --
              "-DMANIFOLD_SANITIZE=$san" -DMANIFOLD_BUILD_BENCHMARKS=OFF)
fi
"$root/scripts/setup.sh" "${setup_args[@]}"
cd "$build_dir"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export TSAN_OPTIONS="${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1}"
ctest --output-on-failure -j "${MANIFOLD_JOBS:-$(nproc)}" --timeout 300 "$@"
