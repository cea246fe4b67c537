#!/usr/bin/env bash
# Fuzzes manifold's input paths with libFuzzer for a bounded time, one target after another.
#   scripts/fuzz.sh [seconds] [target ...]     (default 60 s each, every target)
# Targets (tests/fuzz/CMakeLists.txt):
#   usarsim         the USARSim codec (framer + parser + decoder + encoder, both dialects)
#   station_intake  lines -> station StreamDecoder -> RobotTracks / slam::RobotSlam
#   carmen          the CARMEN reader and what replay measures of a log
#   session_log     the session-log reader, its writer's round trip, replay's source over it
#   config          world, SLAM, mission and simulator config loading
# Configures a separate clang build in build-fuzz (MANIFOLD_FUZZ=ON, ASan + UBSan), builds only
# the targets asked for, seeds each corpus at run time from the repository's own files (the
# protocol samples, tests/usarsim/data session logs, maps/*/world.yaml, config/*.yaml) and, for
# CARMEN, from ../shared/datasets when present (nothing of it is committed), then runs each
# target for `seconds` and prints a table: target, wall seconds it ran, execs, corpus size,
# crashes (inputs written to the artifacts folder by this run).
# Crashing inputs are written to build-fuzz/fuzz-artifacts/<target>/; turn each into a
# regression test in the normal suite. Exit status 1 when any target found one.
# Environment: MANIFOLD_FUZZ_BUILD_DIR, MANIFOLD_USARSIM_SAMPLES_DIR, MANIFOLD_DATASETS_DIR,
# CXX (default clang++-14), MANIFOLD_JOBS (build parallelism, default 2), MANIFOLD_FUZZ_MAX_LEN
# (bytes per input, default 8192), MANIFOLD_FUZZ_NICE (niceness of the runs, default 15),
# MANIFOLD_FUZZ_TIMEOUT (seconds one input may take before libFuzzer calls it a hang, default
# 20; at nice 19 beside a build an input that takes 50 ms has been starved past 25 s).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(usarsim station_intake carmen session_log config)
build="${MANIFOLD_FUZZ_BUILD_DIR:-$root/build-fuzz}"
samples="${MANIFOLD_USARSIM_SAMPLES_DIR:-$root/../shared/usarsim/samples}"
datasets="${MANIFOLD_DATASETS_DIR:-$root/../shared/datasets}"
cxx="${CXX:-clang++-14}"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

for t in "${targets[@]}"; do
  case "$t" in
    usarsim|station_intake|carmen|session_log|config) ;;
    *) echo "unknown target '$t' (usarsim station_intake carmen session_log config)" >&2; exit 2 ;;
  esac
done

mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$cxx" \
  "${launcher[@]}" -DMANIFOLD_FUZZ=ON -DMANIFOLD_SANITIZE=address,undefined \
  >"$build/configure.log" 2>&1 || { echo "configure failed, see $build/configure.log" >&2; exit 1; }
cmake --build "$build" -j "${MANIFOLD_JOBS:-2}" --target "${targets[@]/%/_fuzz}"

# --- seeds -------------------------------------------------------------------------------
# The records of a session log as station_intake lines: one prefix byte ('<' robot A received,
# '>' A sent, '=' B received, '?' B sent; tests/fuzz/station_intake_fuzz.cpp), then the line.
intake_lines() {  # log robot-offset(0 or 1)
  grep -v '^#' "$1" | awk -v b="$2" '{
    d = $3; line = $0; for (i = 0; i < 3; i++) sub(/^[^ ]* /, "", line);
    c = (d == ">") ? (b ? "?" : ">") : (b ? "=" : "<"); print c line }'
}

seed_usarsim() {
  local corpus="$1" n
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
    echo "no samples at $samples; the codec starts from the session logs only" >&2
  fi
  for f in "$root"/tests/usarsim/data/*.log; do
    # The first 60 kinds of line; awk reads to the end (a reader that stops early, as `head`,
    # kills the writers with SIGPIPE: a failure under pipefail).
    grep -v '^#' "$f" | cut -d' ' -f4- | grep -v '^$' | awk '!seen[$1 $2 $3]++ && k++ < 60' | {
      n=0
      while IFS= read -r line; do
        n=$((n + 1))
        printf '%s\r\n' "$line" >"$corpus/session-$(basename "$f" .log)-$n"
      done
    }
  done
}

seed_station_intake() {
  local corpus="$1" f base
  for f in "$root"/tests/usarsim/data/*.log; do
    base="$(basename "$f" .log)"
    # Windows of 12 records (the first ones hold the GETCONF/GETGEO replies and INIT).
    intake_lines "$f" 0 | split -l 12 -d -a 3 - "$corpus/$base-"
    # Two robots: the same session as A and as B, interleaved.
    paste -d '\n' <(intake_lines "$f" 0 | head -24) <(intake_lines "$f" 1 | head -24) \
      >"$corpus/$base-two"
  done
}

seed_carmen() {
  local corpus="$1" f base n=0
  if [ ! -d "$datasets" ]; then
    echo "no datasets at $datasets; CARMEN seeds are the message layouts only" >&2
  else
    for f in "$datasets"/*/*.log.gz "$datasets"/*/*.clf; do
      [ -f "$f" ] || continue
      base="$(basename "$f")"
      # The header and the first records, then a window further in, then one line per type.
      # (|| true: head closing the pipe early is no failure)
      { zcat -f "$f" | head -12 >"$corpus/$base-head"; } || true
      { zcat -f "$f" | sed -n '2000,2006p;2007q' >"$corpus/$base-mid"; } || true
      { zcat -f "$f" | awk '!seen[$1]++' | head -12 >"$corpus/$base-types"; } || true
      gzip -c "$corpus/$base-head" >"$corpus/$base-head.gz"
      n=$((n + 1))
    done
  fi
  printf 'ODOM 0 0 0 0 0 0 0.1 host 0.1\nFLASER 3 1 2 3 0 0 0 0 0 0 0.2 host 0.2\n' \
    >"$corpus/layouts"
  printf 'ROBOTLASER1 0 -1.57 3.14 1.57 80 0.01 0 3 1 2 3 0 0 0 0 0 0 0 0 0 0 0 0 0.3 h 0.3\n' \
    >"$corpus/robotlaser"
}

seed_session_log() {
  local corpus="$1" f base
  for f in "$root"/tests/usarsim/data/*.log; do
    base="$(basename "$f" .log)"
    head -40 "$f" >"$corpus/$base-head"
    { awk '/^#/ && k++ < 5' "$f"; grep -v '^#' "$f" | sed -n '100,130p'; } >"$corpus/$base-mid"
  done
}

seed_config() {
  local corpus="$1" f name
  for f in "$root"/maps/*/world.yaml; do
    name="$(basename "$(dirname "$f")")"
    # The fuzz target serves `map.pgm` (a free 20 m room) and `fuzz.pgm` (after "#image").
    { printf '0'; sed 's/^image: .*/image: map.pgm/' "$f"; } >"$corpus/world-$name"
  done
  { printf '0'; sed 's/^image: .*/image: fuzz.pgm/' "$root/maps/testroom/world.yaml"
    printf '#image\nP5\n4 4\n255\n'; head -c 16 /dev/zero | tr '\0' '\376'; } >"$corpus/world-image"
  for f in "$root"/config/slam.yaml "$root"/config/missions/slam-*.yaml; do
    [ -f "$f" ] && { printf '1'; cat "$f"; } >"$corpus/slam-$(basename "$f")"
  done
  for f in "$root"/config/missions/*.yaml; do
    { printf '2'; cat "$f"; } >"$corpus/mission-$(basename "$f")"
  done
  { printf '3'; cat "$root/config/sim.yaml"; } >"$corpus/sim"
}

# --- dictionaries ------------------------------------------------------------------------
protocol_words() {
  for w in '{' '}' '}{' '\x0D\x0A' ',' ', ' SEN STA NFO CONF GEO RES INIT DRIVE SET GETCONF GETGEO \
           GETSTARTPOSES Type Name Time Range FOV Resolution RangeScanner Odometry INS GroundTruth \
           RFID VictRFID VictSensor Touch Encoder Sonar Location Orientation Pose ID Mem PartName \
           Status NoVictims Tick StartPoses Gametype Level TimeLimit Battery GroundVehicle Left Right \
           Normalized True False Mount Fov MaxRange MinRange ClassName Start Rotation RFIDTag View \
           Paning Panning Tilting HARD MountLink Opcode Params Light Flip LightToggle RFIDReleaser; do
    printf '"%s"\n' "$w"
  done
}

make_dict() {  # target file
  case "$1" in
    usarsim|station_intake) protocol_words ;;
    session_log) protocol_words; printf '"# manifold-session 1\\x0A"\n"# robots "\n" < "\n" > "\n' ;;
    carmen)
      for w in FLASER ODOM ROBOTLASER1 PARAM NEFF SYNC RLASER TRUEPOS nohost '\x0A' ' ' '1e300' \
               '-0' 'nan' 'inf' '81.91'; do printf '"%s"\n' "$w"; done ;;
    config)
      # Every key of the shipped files, and YAML's own punctuation.
      cat "$root"/config/*.yaml "$root"/config/missions/*.yaml "$root"/maps/*/world.yaml |
        grep -oE '[A-Za-z_][A-Za-z0-9_]*:' | sort -u | sed 's/.*/"&"/'
      for w in '{' '}' '[' ']' ', ' '- ' '\x0A  ' '.inf' '-.inf' '.nan' '~' 'null' 'true' \
               'false' '&a' '*a' '<<' '!!str' '"' "'"; do printf '"%s"\n' "$w"; done ;;
  esac >"$2"
}

# --- runs --------------------------------------------------------------------------------
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
summary=()
found=0
for t in "${targets[@]}"; do
  corpus="$build/fuzz-corpus/$t"
  artifacts="$build/fuzz-artifacts/$t"
  [ "$t" = usarsim ] && corpus="$build/fuzz-corpus"  # the codec's corpus of earlier runs
  mkdir -p "$corpus" "$artifacts"
  "seed_$t" "$corpus"
  make_dict "$t" "$build/$t.dict"
  log="$build/fuzz-$t.log"
  echo "== $t: $seconds s, corpus $corpus ($(find "$corpus" -maxdepth 1 -type f | wc -l) files)," \
       "log $log"
  rc=0
  started=$(date +%s)
  nice -n "${MANIFOLD_FUZZ_NICE:-15}" "$build/fuzz/${t}_fuzz" -max_total_time="$seconds" \
    -max_len="${MANIFOLD_FUZZ_MAX_LEN:-8192}" -rss_limit_mb=2048 -timeout="${MANIFOLD_FUZZ_TIMEOUT:-20}" -print_final_stats=1 \
    -dict="$build/$t.dict" -artifact_prefix="$artifacts/" "$corpus" >"$log" 2>&1 || rc=$?
  ran=$(($(date +%s) - started))  # wall seconds, with loading the corpus; less on a crash
  execs="$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' || true)"
  # Crashes, leaks, timeouts and out-of-memory inputs; a slow-unit-* (libFuzzer's report of an
  # input over 10 s, which at nice 19 beside a build can be one that runs in milliseconds) is
  # listed apart, to be rerun by hand.
  crashes="$(find "$artifacts" -maxdepth 1 -type f -newer "$build/$t.dict" ! -name 'slow-unit-*' | wc -l)"
  slow="$(find "$artifacts" -maxdepth 1 -type f -newer "$build/$t.dict" -name 'slow-unit-*' | wc -l)"
  [ "$slow" -eq 0 ] || echo "   $slow slow unit(s) in $artifacts (rerun: $build/fuzz/${t}_fuzz FILE)"
  [ "$rc" -eq 0 ] || [ "$crashes" -gt 0 ] || crashes="rc $rc"
  [ "$crashes" = 0 ] || { found=1; grep -E '^(==|SUMMARY|.*ERROR)' "$log" | head -5 || true; }
  summary+=("$(printf '%-15s %7s %10s %7s %s' "$t" "$ran" "${execs:-?}" \
    "$(find "$corpus" -maxdepth 1 -type f | wc -l)" "$crashes")")
done
printf '%-15s %7s %10s %7s %s\n' target seconds execs corpus crashes
printf '%s\n' "${summary[@]}"
exit "$found"
