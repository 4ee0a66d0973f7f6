#!/usr/bin/env bash
# The README's picture: one run of siftvs_live on ViSP's simulated free camera (--simulate the project's
# texture, --robot camera-sim, from START: mm and deg off the goal), its annotated camera view at the second
# frame (the matches and the features drawn: OUT/view.png) beside the camera's path to the goal by the
# simulator's truth (OUT/log.csv's truth columns), composed by scripts/front_picture.py into OUT/front.png.
# Usage: scripts/front_picture.sh [OUT_DIR] [START]   (default: results/front "80 -60 120 15 -12 70")
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
out=${1:-results/front}
start=${2:-80 -60 120 15 -12 70}
scripts/install-deps.sh
cmake --preset release
cmake --build --preset release --target siftvs_live
mkdir -p "$out"
live=(build/release/apps/siftvs_live/siftvs_live --simulate models/assets/target_texture.png --robot camera-sim
  --start "$start" --headless)
# the view after two frames: the iteration limit ends that run (exit status 4)
"${live[@]}" --max-iterations 2 --screenshot "$out/view.png" > "$out/view.txt" || status=$?
[[ ${status:-0} == 4 ]] || { echo "front_picture: the two-frame run exited with ${status:-0}, not 4" >&2; exit 1; }
"${live[@]}" --log "$out/log.csv" | tee "$out/run.txt"
/usr/bin/python3 scripts/front_picture.py "$out"
git rev-parse --short HEAD > "$out/commit.txt" 2>/dev/null || true
