#!/usr/bin/env bash
# The main job: sets up (packages + Release build), then serves the default world
# (maps/office/world.yaml) with manifold's USARSim-compatible simulator on 127.0.0.1:3000
# until Ctrl-C. Extra arguments go to `manifold sim` (e.g. --duration 60 --time-scale 4).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
cd "$root"
exec "$root/build/app/manifold" sim --world maps/office/world.yaml --port 3000 "$@"
