#!/usr/bin/env bash
# The hemisphere protocol on a tabletop scene, through a visual memory and with one reference: the camera 30-70 deg
# off the table's normal (never under it), 0.5-0.8 m from the goal's centre, its axis through the look-at circles
# about the goal (0.025 m steps), any roll; the memory: the goal and rings at 25, 45 and 65 deg of 8, 12 and 16
# views at 0.5 and 0.7 m (73 key views, taught from the clean scene); 300 iterations, the same starts for both.
# Usage: scripts/run_tabletop_views.sh [OUT_DIR] [STARTS] [SCENE]   (default: results/tabletop 150 tabletop)
# SIFTVS_BENCHMARK_JOBS (default 2) workers; SIFTVS_TABLETOP_GEOMETRY (default fundamental) the verification.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
out=${1:-results/tabletop}
starts=${2:-150}
scene=${3:-tabletop}
jobs=${SIFTVS_BENCHMARK_JOBS:-2}
geometry=${SIFTVS_TABLETOP_GEOMETRY:-fundamental}

scripts/install-deps.sh
cmake --preset release
cmake --build --preset release --target siftvs_benchmark # only what it runs
bench=build/release/apps/siftvs_benchmark/siftvs_benchmark
common=(--scene "$scene" --dof 6 --sampler hemisphere --off-axis-deg 30:70 --distance-m 0.5:0.8 --circle-step-m 0.025
  --roll-deg 180 --width 640 --height 480 --max-iterations 300 --seed 1 --starts "$starts" --jobs "$jobs"
  --methods decoupled:full --geometry "$geometry")

echo "== hemisphere through the memory ($starts starts)"
"$bench" "${common[@]}" --key-views rings:25,45,65:8,12,16:0.5,0.7 --out "$out/hemisphere_memory"
echo "== hemisphere, one reference ($starts starts)"
"$bench" "${common[@]}" --out "$out/hemisphere_single"
git rev-parse --short HEAD > "$out/commit_views.txt" 2>/dev/null || true
