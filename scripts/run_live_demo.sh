#!/usr/bin/env bash
# The figures of docs/on-your-robot.md and the README's "Using it" section: the loop on ViSP's own
# simulators through the library's ViSP adapters, with the defaults (decoupled:full, 640x480, 502.3 px).
#  - examples/servo_on_visp_robot: VispRobot on vpSimulatorViper850, GrabberObserver on the image simulator
#  - siftvs_live --simulate models/assets/target_texture.png with --robot camera-sim and viper850-sim,
#    from the same start, 40 -30 60 mm and 10 -8 50 deg off the goal: stdout and the per-frame log
# Usage: scripts/run_live_demo.sh [OUT_DIR]   (default: results/live)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
out=${1:-results/live}
scripts/install-deps.sh
cmake --preset release
cmake --build --preset release --target siftvs_live servo_on_visp_robot
mkdir -p "$out"
build/release/examples/servo_on_visp_robot/servo_on_visp_robot | tee "$out/servo_on_visp_robot.txt"
for robot in camera-sim viper850-sim; do
  build/release/apps/siftvs_live/siftvs_live --simulate models/assets/target_texture.png --robot "$robot" \
    --start "40 -30 60 10 -8 50" --headless --log "$out/$robot.csv" | tee "$out/$robot.txt"
done
git rev-parse --short HEAD > "$out/commit.txt" 2>/dev/null || true
