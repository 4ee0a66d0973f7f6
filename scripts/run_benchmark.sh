#!/usr/bin/env bash
# The benchmark's default protocol: every method on the default texture at 640x480, on the same
# random starts (seed 1):
#   - 6DOF free camera: 150 starts within +-60 mm, +-20 deg of tilt and +-180 deg of roll;
#   - 4DOF Katana: 150 starts within +-40 mm and +-90 deg of roll (starts the arm cannot reach are
#     redrawn, and counted in runs.csv's redraws column).
# Installs missing Debian packages, builds the release preset, runs both with 2 worker threads and
# writes OUT/free6 and OUT/katana4 (runs.csv, results.json, results.md, figures), then OUT/summary.md.
# An interrupted run (Ctrl-C) resumes where it stopped when started again with the same OUT.
# Usage: scripts/run_benchmark.sh [OUT_DIR]   (default: results/benchmark)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
out=${1:-results/benchmark}
jobs=${SIFTVS_BENCHMARK_JOBS:-2}

scripts/install-deps.sh
cmake --preset release
cmake --build --preset release --target siftvs_benchmark # only what it runs

bench=build/release/apps/siftvs_benchmark/siftvs_benchmark
common=(--width 640 --height 480 --max-iterations 150 --seed 1 --starts 150 --jobs "$jobs")
echo "== 6DOF free camera"
"$bench" --scene free --dof 6 --translation-mm 60 --tilt-deg 20 --roll-deg 180 "${common[@]}" --out "$out/free6"
echo "== 4DOF Katana"
"$bench" --scene katana --dof 4 --translation-mm 40 --tilt-deg 0 --roll-deg 90 "${common[@]}" --out "$out/katana4"
{
  echo "# siftvs_benchmark, default protocol"
  echo
  echo "## 6DOF free camera: 150 starts within +-60 mm, +-20 deg tilt, +-180 deg roll"
  sed '1,2d' "$out/free6/results.md"
  echo
  echo "## 4DOF Katana: 150 starts within +-40 mm, +-90 deg roll"
  sed '1,2d' "$out/katana4/results.md"
} >"$out/summary.md"
echo
cat "$out/summary.md"
