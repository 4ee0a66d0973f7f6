#!/usr/bin/env bash
# The look-at protocol (ViT-VS's starts, docs/benchmark.md): every method with the library's defaults
# on the poster scene, STARTS starts (default 150, seed 1), clean and with ViT-VS's perturbation; then
# the ablation, each part of the perturbation alone, on the first ABLATION_STARTS starts (default 40).
# Writes OUT/clean, OUT/vitvs and OUT/ablation_{erase,brightness-contrast,static-noise}, then
# OUT/tables.md (scripts/lookat_table.py: the README's and docs/benchmark.md's tables). An
# interrupted run resumes where it stopped when started again with the same OUT.
# Usage: scripts/run_lookat.sh [OUT_DIR] [STARTS] [ABLATION_STARTS]   (default: results/lookat 150 40)
# SIFTVS_LOOKAT_ONLY=REGEX runs only the directories whose name matches (e.g. '^ablation').
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
out=${1:-results/lookat}
starts=${2:-150}
ablation_starts=${3:-40}
jobs=${SIFTVS_BENCHMARK_JOBS:-2}
only=${SIFTVS_LOOKAT_ONLY:-}

scripts/install-deps.sh
cmake --preset release
cmake --build --preset release --target siftvs_benchmark # only what it runs
bench=build/release/apps/siftvs_benchmark/siftvs_benchmark
common=(--scene poster --dof 6 --sampler look-at --width 640 --height 480 --max-iterations 200 --seed 1
  --jobs "$jobs")

# run NAME STARTS ARGS...: one siftvs_benchmark run
run() {
  local name=$1 n=$2
  shift 2
  [[ -z $only || $name =~ $only ]] || return 0
  echo "== $name ($n starts)"
  "$bench" "${common[@]}" --starts "$n" "$@" --out "$out/$name"
}

run clean "$starts"
run vitvs "$starts" --perturbation vitvs
for part in erase brightness-contrast static-noise; do
  run "ablation_$part" "$ablation_starts" --methods decoupled:full,points --perturbation "$part"
done
# the tables of the README and docs/benchmark.md, once both main runs are there
if [[ -f $out/clean/results.json && -f $out/vitvs/results.json ]]; then
  python3 scripts/lookat_table.py --results "$out" --out "$out/tables.md"
fi
