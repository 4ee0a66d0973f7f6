#!/usr/bin/env bash
# The look-at protocol on the tabletop scene (models/scene_tabletop.xml), clean and with the ViT-VS perturbation
# applied to every object's texture: the sampler scaled to the scene (the reference camera is 0.50 m from the goal
# against the poster's 0.60 m, so the box of camera centres is 1.0 x 1.0 x 0.25 m; the axis aims at 4 circles of
# 0.025 m steps about the goal's centre, up to 0.10 m off: 40 % of the goal's width, as the poster protocol's
# 0.32 m is of the poster's), roll +-120 deg, 200 iterations, the same starts for every method.
# Usage: scripts/run_tabletop.sh [OUT_DIR] [STARTS] [SCENE]   (default: results/tabletop 150 tabletop)
# SIFTVS_BENCHMARK_JOBS (default 2) workers; SIFTVS_TABLETOP_METHODS (default decoupled:full,points,moments).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
out=${1:-results/tabletop}
starts=${2:-150}
scene=${3:-tabletop}
jobs=${SIFTVS_BENCHMARK_JOBS:-2}
methods=${SIFTVS_TABLETOP_METHODS:-decoupled:full,points,moments}

scripts/install-deps.sh
cmake --preset release
cmake --build --preset release --target siftvs_benchmark # only what it runs
bench=build/release/apps/siftvs_benchmark/siftvs_benchmark
common=(--scene "$scene" --dof 6 --sampler look-at --box-m 1.0 1.0 0.25 --circle-step-m 0.025 --roll-deg 120
  --width 640 --height 480 --max-iterations 200 --seed 1 --starts "$starts" --jobs "$jobs" --methods "$methods")

echo "== clean ($starts starts)"
"$bench" "${common[@]}" --out "$out/clean"
echo "== vitvs ($starts starts)"
"$bench" "${common[@]}" --perturbation vitvs --out "$out/vitvs"
git rev-parse --short HEAD > "$out/commit.txt" 2>/dev/null || true
