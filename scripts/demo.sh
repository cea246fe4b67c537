#!/usr/bin/env bash
# The main job: sets up (packages + Release build), then `manifold demo`: the simulator on a
# free loopback port with the default world (maps/office/world.yaml), a 4-robot mission of 300
# simulated seconds at time-scale 5 (about a minute), outputs in out/demo/, and at the end the
# map's quality and every trajectory's error against the simulator's truth.
# Extra arguments go to `manifold demo` (e.g. --robots 2 --duration 120; see --help).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
cd "$root"
exec "$root/build/app/manifold" demo --out out/demo "$@"
