#!/usr/bin/env bash
# Sets up (installs what is missing, builds) and runs the main job on the bundled demo mission:
# opens the GUI when there is a display; without one, runs the same mission headless and says
# where it wrote everything.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
mission=resources/missions/demo.json
cli=build/app/vizir-cli
gui=build/app/vizir
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -x "$gui" ]; then
  exec "$gui" "$mission"
fi
out=out/demo
mkdir -p "$out"
echo "No display: running the demo mission headless into $out/"
"$cli" check "$mission"
"$cli" guidance "$mission" --step 0.1 --out "$out/guidance.csv"
"$cli" simulate "$mission" --step 0.1 --out "$out/sim.csv" --summary "$out/summary.json"
"$cli" represent "$mission" --interval-s 20 --out "$out/fit.json"
"$cli" imv-map resources/missions/seed002_fig5.json --law optimal --grid-deg 70 --step-deg 2 \
  --out "$out/imv_map.csv"
"$cli" synth-telemetry "$mission" --out "$out/telemetry.csv" --noise-attitude-arcsec 60 --gaps 600:610
"$cli" replay "$out/telemetry.csv" --scenario "$mission" --out "$out/replay.csv"
if [ -x "$gui" ]; then  # no display: vizir and the render command use the osmesa platform
  "$cli" render "$mission" --from 560 --to 570 --fps 5 --size 1280x720 --view orbit \
    --out "$out/frames" --video "$out/frames.mp4"
  "$gui" "$mission" --screenshot "$out/main_window.png" --at-time 730 --size 1280x800
  "$gui" "$mission" --telemetry "$out/telemetry.csv" --at-time 565 --size 1600x900 --show-3d \
    --screenshot "$out/main_window_3d.png" --screenshot-3d "$out/telemetry_beside_simulation.png"
fi
echo "Demo outputs:"
for f in "$out"/*; do echo "  $f"; done
