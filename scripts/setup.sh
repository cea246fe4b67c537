#!/usr/bin/env bash
# Installs the Debian packages manifold needs (idempotent, fast when all are present)
# and configures + builds Release into build/.
#   scripts/setup.sh [--no-build] [--build-dir DIR] [--build-type TYPE] [-- extra cmake args]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="$root/build"
build_type=Release
do_build=1
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --no-build) do_build=0 ;;
    --build-dir) build_dir="$2"; shift ;;
    --build-type) build_type="$2"; shift ;;
    --) shift; extra=("$@"); break ;;
    -h|--help) sed -n 2,4p "$0"; exit 0 ;;
    *) echo "setup.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
  shift
done

# gdal-bin and chromium are test dependencies only (tests/io reads the GeoTIFFs back with
# gdalinfo; tests/web/browser_test.cpp loads the operator's page in Chromium).
packages=(build-essential cmake pkg-config zlib1g-dev python3
  libboost-dev libeigen3-dev libopencv-dev libyaml-cpp-dev libceres-dev
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev libspdlog-dev
  libtiff-dev libgeotiff-dev gdal-bin chromium)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

[ "$do_build" -eq 1 ] || exit 0
jobs="${MANIFOLD_JOBS:-$(nproc)}"
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE="$build_type" "${extra[@]}" >/dev/null
cmake --build "$build_dir" -j "$jobs"
