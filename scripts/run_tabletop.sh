#!/usr/bin/env bash
# The tabletop's protocols (models/scene_tabletop.xml, or scene_tabletop_b.xml with SCENE tabletop_b), the same
# starts for every method:
#  lookat: ViT-VS's look-at sampler scaled to the scene (the reference camera is 0.50 m from the goal against the
#    poster's 0.60 m, so the box of camera centres is 1.0 x 1.0 x 0.25 m; the axis aims at 4 circles of 0.025 m steps
#    about the goal's centre, up to 0.10 m off: 40 % of the goal's width, as the poster protocol's 0.32 m is of the
#    poster's), roll +-120 deg, 200 iterations; clean (OUT/clean) and with the ViT-VS perturbation on every
#    object's texture (OUT/vitvs); the library's defaults; then decoupled:full with the tabletops' setting,
#    --final-stage points, the same starts (OUT/clean_point_stage, OUT/vitvs_point_stage).
#  views: the hemisphere sampler, 30-70 deg off the table's normal (never under it), 0.5-0.8 m from the goal's
#    centre, the axis through the look-at circles, any roll, 300 iterations, --geometry fundamental; through a
#    memory of the goal and rings at 25, 45 and 65 deg of 8, 12 and 16 views at 0.5 and 0.7 m (73 key views, taught
#    from the clean scene; OUT/hemisphere_memory) and with the goal view alone (OUT/hemisphere_single), both
#    again with --final-stage points (OUT/hemisphere_memory_point_stage, OUT/hemisphere_single_point_stage).
# Usage: scripts/run_tabletop.sh [OUT_DIR] [STARTS] [SCENE]   (default: results/tabletop 150 tabletop)
# SIFTVS_BENCHMARK_JOBS (default 2) workers; SIFTVS_TABLETOP_ONLY a regex of the parts to run (lookat, views);
# SIFTVS_TABLETOP_METHODS the look-at's methods (default decoupled:full,points,moments).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
out=${1:-results/tabletop}
starts=${2:-150}
scene=${3:-tabletop}
jobs=${SIFTVS_BENCHMARK_JOBS:-2}
only=${SIFTVS_TABLETOP_ONLY:-}
methods=${SIFTVS_TABLETOP_METHODS:-decoupled:full,points,moments}

scripts/install-deps.sh
cmake --preset release
cmake --build --preset release --target siftvs_benchmark # only what it runs
bench=build/release/apps/siftvs_benchmark/siftvs_benchmark
common=(--scene "$scene" --dof 6 --width 640 --height 480 --seed 1 --starts "$starts" --jobs "$jobs")
lookat=(--sampler look-at --box-m 1.0 1.0 0.25 --circle-step-m 0.025 --roll-deg 120 --max-iterations 200)
views=(--sampler hemisphere --off-axis-deg 30:70 --distance-m 0.5:0.8 --circle-step-m 0.025 --roll-deg 180
  --max-iterations 300 --geometry fundamental)

run() { # part name args...
  local part=$1 name=$2
  shift 2
  [[ -z $only || $part =~ $only ]] || return 0
  echo "== $name ($starts starts)"
  "$bench" "${common[@]}" "$@" --out "$out/$name"
}

run lookat clean "${lookat[@]}" --methods "$methods"
run lookat vitvs "${lookat[@]}" --methods "$methods" --perturbation vitvs
stage=(--methods decoupled:full --final-stage points)
run lookat clean_point_stage "${lookat[@]}" "${stage[@]}"
run lookat vitvs_point_stage "${lookat[@]}" "${stage[@]}" --perturbation vitvs
run views hemisphere_memory "${views[@]}" --methods decoupled:full --key-views rings:25,45,65:8,12,16:0.5,0.7
run views hemisphere_single "${views[@]}" --methods decoupled:full
run views hemisphere_memory_point_stage "${views[@]}" "${stage[@]}" --key-views rings:25,45,65:8,12,16:0.5,0.7
run views hemisphere_single_point_stage "${views[@]}" "${stage[@]}"
[[ -z $only || lookat =~ $only ]] && python3 scripts/lookat_table.py --results "$out" --out "$out/tables.md"
git rev-parse --short HEAD > "$out/commit.txt" 2>/dev/null || true
