#!/usr/bin/env bash
# The photometric baseline (ViSP's vpFeatureLuminance, issue 20) on the committed protocols, on the same
# starts as the other methods' runs (the starts depend on the protocol and the seed only):
#   default/free6, default/katana4  the default protocol (docs/results/benchmark)
#   large                           the large starts (100 mm, 30 deg, 180 deg; docs/results/robustness)
#   lookat_clean, lookat_vitvs      the look-at protocol, clean and perturbed (docs/results/lookat)
# then its basin and its light on the poster, paired with decoupled:full and points in the same runs (so
# that their stage times compare in one run):
#   basin_1 .. basin_4              uniform starts of (10 mm, 2 deg tilt, 5 deg roll) times 1, 2, 4, 8
#   light_0.8                       basin_2's starts, the current frames lit at 0.8 times the reference's
# Usage: scripts/run_photometric.sh [OUT [STARTS [BASIN_STARTS]]]   (default results/photometric 150 40)
# A run that exists with the same protocol resumes; SIFTVS_PHOTOMETRIC_ONLY=REGEX runs the matching names.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
out=${1:-results/photometric}
starts=${2:-150}
basin_starts=${3:-40}
jobs=${SIFTVS_BENCHMARK_JOBS:-2}
only=${SIFTVS_PHOTOMETRIC_ONLY:-}

scripts/install-deps.sh
cmake --preset release
cmake --build --preset release --target siftvs_benchmark # only what it runs
bench=build/release/apps/siftvs_benchmark/siftvs_benchmark

run() {
  local name=$1
  shift
  [[ -z $only || $name =~ $only ]] || return 0
  echo "== $name"
  "$bench" "$@" --seed 1 --width 640 --height 480 --jobs "$jobs" --no-figures --out "$out/$name" >"$out/$name.log" 2>&1
  grep '^| [a-z]' "$out/$name/results.md" | head -4
}

mkdir -p "$out/default"
one=(--methods photometric --starts "$starts")
run default/free6 --scene free --dof 6 --translation-mm 60 --tilt-deg 20 --roll-deg 180 --max-iterations 150 "${one[@]}"
run default/katana4 --scene katana --dof 4 --translation-mm 40 --tilt-deg 0 --roll-deg 90 --max-iterations 150 "${one[@]}"
run large --scene free --dof 6 --translation-mm 100 --tilt-deg 30 --roll-deg 180 --max-iterations 150 "${one[@]}"
lookat=(--scene poster --dof 6 --sampler look-at --max-iterations 200 "${one[@]}")
run lookat_clean "${lookat[@]}"
run lookat_vitvs "${lookat[@]}" --perturbation vitvs

paired=(--scene poster --dof 6 --max-iterations 200 --methods photometric,decoupled:full,points --starts "$basin_starts")
for k in 1 2 4 8; do
  i=$((k == 1 ? 1 : k == 2 ? 2 : k == 4 ? 3 : 4))
  run "basin_$i" "${paired[@]}" --translation-mm $((10 * k)) --tilt-deg $((2 * k)) --roll-deg $((5 * k))
done
run light_0.8 "${paired[@]}" --translation-mm 20 --tilt-deg 4 --roll-deg 10 --light-intensity 0.8
