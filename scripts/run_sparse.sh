#!/usr/bin/env bash
# Sparse scenes (models/scene_sparse.xml: one 14 x 10.5 cm package, 6 % of the image, on a plain table):
# the look-at protocol scaled to the scene (the camera 0.45 m above the package, 0.75 of the poster's 0.60 m,
# so the box of camera centres is 0.9 x 0.9 x 0.225 m and the look-at circles 0.019 m apart; roll +-120 deg,
# 200 iterations), decoupled:full with the default perception (a sparse reference is detected at full
# resolution, SiftOptions::sparseKeypoints) in OUT/adaptive and with the downscale fixed at 0.6
# (--sparse-keypoints 0, the behaviour before) in OUT/fixed, on the same starts; then OUT/README.md compares
# them start by start (successes, verified matches per frame).
# Usage: scripts/run_sparse.sh [OUT_DIR] [STARTS]   (default: results/sparse 50)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
out=${1:-results/sparse}
starts=${2:-50}
scripts/install-deps.sh
cmake --preset release
cmake --build --preset release --target siftvs_benchmark
bench=build/release/apps/siftvs_benchmark/siftvs_benchmark
protocol=(--scene sparse --dof 6 --sampler look-at --box-m 0.9 0.9 0.225 --circle-step-m 0.019 --roll-deg 120
  --max-iterations 200 --starts "$starts" --methods decoupled:full --jobs 2)
"$bench" "${protocol[@]}" --out "$out/adaptive"
"$bench" "${protocol[@]}" --sparse-keypoints 0 --out "$out/fixed"
python3 scripts/sparse_table.py "$out/adaptive" "$out/fixed" > "$out/README.md"
git rev-parse --short HEAD > "$out/commit.txt" 2>/dev/null || true
cat "$out/README.md"
