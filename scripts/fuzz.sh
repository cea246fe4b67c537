#!/usr/bin/env bash
# Fuzzes the USARSim codec (framer + parser + decoder + encoder) with libFuzzer for a bounded time.
#   scripts/fuzz.sh [seconds]        (default 60)
# Configures a separate clang build in build-fuzz (MANIFOLD_FUZZ=ON, ASan + UBSan), builds only
# the usarsim_fuzz target, seeds a corpus from the protocol samples and runs. Crashing inputs are
# written to build-fuzz/fuzz-artifacts/; add them to tests/usarsim/malformed_test.cpp.
# Environment: MANIFOLD_FUZZ_BUILD_DIR, MANIFOLD_USARSIM_SAMPLES_DIR, CXX (default clang++-14),
# MANIFOLD_JOBS (build parallelism, default 2), MANIFOLD_FUZZ_MAX_LEN (bytes per input, default 8192).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
build="${MANIFOLD_FUZZ_BUILD_DIR:-$root/build-fuzz}"
samples="${MANIFOLD_USARSIM_SAMPLES_DIR:-$root/../shared/usarsim/samples}"
cxx="${CXX:-clang++-14}"

mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$cxx" \
  -DMANIFOLD_FUZZ=ON -DMANIFOLD_SANITIZE=address,undefined >"$build/configure.log" 2>&1 ||
  { echo "configure failed, see $build/configure.log" >&2; exit 1; }
cmake --build "$build" -j "${MANIFOLD_JOBS:-2}" --target usarsim_fuzz

corpus="$build/fuzz-corpus"
artifacts="$build/fuzz-artifacts"
mkdir -p "$corpus" "$artifacts"
# Seeds: each sample line as its own input (with CR LF), and each whole file.
if [ -d "$samples" ]; then
  for f in "$samples"/*.txt; do
    cp "$f" "$corpus/file-$(basename "$f")"
    n=0
    while IFS= read -r line || [ -n "$line" ]; do
      case "$line" in ''|'#'*) continue ;; esac
      n=$((n + 1))
      printf '%s\r\n' "$line" >"$corpus/line-$(basename "$f" .txt)-$n"
    done <"$f"
  done
else
  echo "no samples at $samples; starting from an empty corpus" >&2
fi
# The recorded sessions of both dialects (tests/usarsim/data): a few lines of each kind.
for f in "$root"/tests/usarsim/data/*.log; do
  [ -f "$f" ] || continue
  grep -v '^#' "$f" | cut -d' ' -f4- | grep -v '^$' | awk '!seen[$1 $2 $3]++' | head -60 | {
    n=0
    while IFS= read -r line; do
      n=$((n + 1))
      printf '%s\r\n' "$line" >"$corpus/session-$(basename "$f" .log)-$n"
    done
  }
done
# A dictionary of protocol words helps the fuzzer past the keyword checks.
dict="$build/usarsim.dict"
: >"$dict"
for w in '{' '}' '}{' '\x0D\x0A' ',' ', ' SEN STA NFO CONF GEO RES INIT DRIVE SET GETCONF GETGEO \
         GETSTARTPOSES Type Name Time Range FOV Resolution RangeScanner Odometry INS GroundTruth \
         RFID VictRFID VictSensor Touch Encoder Sonar Location Orientation Pose ID Mem PartName \
         Status NoVictims Tick StartPoses Gametype Level TimeLimit Battery GroundVehicle Left Right \
         Normalized True False Mount Fov MaxRange MinRange ClassName Start Rotation RFIDTag View \
         Paning Panning Tilting HARD MountLink Opcode Params Light Flip LightToggle; do
  printf '"%s"\n' "$w" >>"$dict"
done

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
"$build/fuzz/usarsim_fuzz" -max_total_time="$seconds" -max_len="${MANIFOLD_FUZZ_MAX_LEN:-8192}" -rss_limit_mb=2048 \
  -print_final_stats=1 -dict="$dict" -artifact_prefix="$artifacts/" "$corpus"
