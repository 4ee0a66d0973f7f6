#!/usr/bin/env bash
# The robustness study: each perturbation at three strengths, the decoupled scheme (both
# controllers) against point IBVS, on the benchmark's 6DOF protocol (free camera, +-60 mm, +-20 deg
# tilt, +-180 deg roll; the hand-eye error on the Katana's 4DOF protocol), STARTS starts each
# (default 40); then the targets and the large-start comparison on TARGET_STARTS starts (default
# 150, the default protocol); then docs' table (scripts/robustness_table.py).
# Usage: scripts/run_robustness.sh [OUT_DIR] [STARTS] [TARGET_STARTS]   (default: results/robustness 40 150)
# SIFTVS_ROBUSTNESS_ONLY=REGEX runs only the configurations whose name matches (e.g. '^image_noise|^target_').
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
out=${1:-results/robustness}
starts=${2:-40}
target_starts=${3:-150}
jobs=${SIFTVS_BENCHMARK_JOBS:-2}
only=${SIFTVS_ROBUSTNESS_ONLY:-}

scripts/install-deps.sh
cmake --preset release
cmake --build --preset release --target siftvs_benchmark # only what it runs
bench=build/release/apps/siftvs_benchmark/siftvs_benchmark
methods=decoupled:full,decoupled:one-to-one,points
free6=(--scene free --dof 6 --translation-mm 60 --tilt-deg 20 --roll-deg 180)
katana4=(--scene katana --dof 4 --translation-mm 40 --tilt-deg 0 --roll-deg 90)
common=(--width 640 --height 480 --max-iterations 150 --seed 1 --jobs "$jobs" --no-figures)

# run NAME SCENE-ARGS... -- PERTURBATION-ARGS...: one configuration
run() {
  local name=$1
  shift
  [[ -z $only || $name =~ $only ]] || return 0
  echo "== $name"
  mkdir -p "$out"
  "$bench" "$@" "${common[@]}" --starts "$starts" --methods "$methods" --out "$out/$name" >"$out/$name.log" 2>&1
  grep '^| [a-z]' "$out/$name/results.md" | sed -n '2,4p' | cut -d'|' -f2-3
}

run none "${free6[@]}"
for s in 2 5 10; do run "image_noise_$s" "${free6[@]}" --image-noise "$s"; done
for s in 0.5 1 2; do run "blur_$s" "${free6[@]}" --blur "$s"; done
run light_0.8_20 "${free6[@]}" --light-intensity 0.8 --light-azimuth 20
run light_0.6_45 "${free6[@]}" --light-intensity 0.6 --light-azimuth 45
run light_1.4_90 "${free6[@]}" --light-intensity 1.4 --light-azimuth 90
for s in 5 10 20; do run "intrinsics_$s" "${free6[@]}" --intrinsics-error "$s"; done
for s in -0.05 -0.1 -0.2; do run "distortion_$s" "${free6[@]}" --distortion "$s"; done
for s in 15 30 50; do run "depth_error_$s" "${free6[@]}" --depth-error "$s"; done
for s in 15 30 50; do run "depth_error_${s}_scale" "${free6[@]}" --depth-error "$s" --depth scale; done
for s in 0.15 0.3 0.45; do run "occluder_$s" "${free6[@]}" --occluder "$s"; done
for s in 0.1 0.2 0.3; do run "wrong_matches_$s" "${free6[@]}" --wrong-matches "$s"; done
for s in 0.1 0.2 0.3; do run "wrong_matches_${s}_robust" "${free6[@]}" --wrong-matches "$s" --robust; done
run hand_eye_none "${katana4[@]}"
run hand_eye_1 "${katana4[@]}" --hand-eye "1 1 0 1 1 0"
run hand_eye_2 "${katana4[@]}" --hand-eye "2 2 1 2 2 1"
run hand_eye_5 "${katana4[@]}" --hand-eye "5 5 2 3 3 2"
run objects_free6 --scene objects --camera free_camera --dof 6 --translation-mm 60 --tilt-deg 20 --roll-deg 180 \
  --geometry fundamental
run objects_free6_meanscale --scene objects --camera free_camera --dof 6 --translation-mm 60 --tilt-deg 20 \
  --roll-deg 180 --geometry fundamental --depth-feature scale
run objects_free6_plane --scene objects --camera free_camera --dof 6 --translation-mm 60 --tilt-deg 20 \
  --roll-deg 180 --geometry fundamental --depth plane

# the targets, decoupled with the full L on TARGET_STARTS starts; the large-start comparison with point IBVS
target() {
  local name=$1
  shift
  [[ -z $only || target_$name =~ $only ]] || return 0
  echo "== target: $name ($target_starts starts)"
  mkdir -p "$out"
  "$bench" "$@" "${common[@]}" --starts "$target_starts" --methods decoupled:full --out "$out/target_$name" \
    >"$out/target_$name.log" 2>&1
  grep '^| decoupled' "$out/target_$name/results.md" | head -n 1 | cut -d'|' -f2-3
}
target image_noise_5 "${free6[@]}" --image-noise 5
target intrinsics_10 "${free6[@]}" --intrinsics-error 10
target depth_error_30 "${free6[@]}" --depth-error 30
target wrong_matches_0.2_robust "${free6[@]}" --wrong-matches 0.2 --robust
target objects "${free6[@]/free/objects}" --camera free_camera --geometry fundamental
if [[ -z $only || large =~ $only ]]; then
  echo "== large starts: 100 mm, 30 deg, 180 deg ($target_starts starts)"
  mkdir -p "$out"
  "$bench" --scene free --dof 6 --translation-mm 100 --tilt-deg 30 --roll-deg 180 "${common[@]}" \
    --starts "$target_starts" --methods decoupled:full,decoupled:one-to-one,points --out "$out/large" >"$out/large.log" 2>&1
  grep '^| [a-z]' "$out/large/results.md"
fi

/usr/bin/python3 scripts/robustness_table.py --results "$out" --out "$out/robustness.md"
cat "$out/robustness.md"
