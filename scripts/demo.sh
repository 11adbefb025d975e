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
if [ -x "$gui" ]; then
  "$cli" render "$mission" --from 560 --to 562 --fps 2 --size 1280x720 --view orbit --out "$out/frames"
  QT_QPA_PLATFORM=offscreen "$gui" "$mission" --screenshot "$out/main_window.png" --at-time 730 \
    --size 1280x800
fi
echo "Demo outputs:"
for f in "$out"/*; do echo "  $f"; done
