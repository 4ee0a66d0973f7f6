#!/usr/bin/env bash
# The main job: installs missing Debian packages, builds the release preset, then reproduces the
# paper's experiments on the default texture with real SIFT on rendered images:
#   - 4DOF Katana from dx = 20 mm, dz = 40 mm, dgamma = 25 deg: coupled and decoupled features,
#     full and one-to-one controllers, and the ViSP point and moment baselines;
#   - 6DOF free camera from (30, -20, 30 mm; 8, -8, 30 deg): the same schemes and controllers;
#   - Figure 2: centroid u-component against the lateral error;
# and writes per-run logs and figures, the paper's figures side by side and results.md. The SIFT-moment
# runs use the paper's own depth feature, the mean SIFT scale (--depth-feature scale; the library's
# default is the keypoints' spread), with the library's default matching (refined correspondences).
# Usage: scripts/run_experiments.sh [OUT_DIR]   (default: results). Extra arguments for every
# siftvs_servo run can be given in SIFTVS_SERVO_ARGS (e.g. "--width 320 --height 240").
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
out=${1:-results}

scripts/install-deps.sh
cmake --preset release
cmake --build --preset release --target siftvs_servo siftvs_figure2 # only what it runs

servo=build/release/apps/siftvs_servo/siftvs_servo
figure2=build/release/apps/siftvs_figure2/siftvs_figure2
read -r -a extra <<<"${SIFTVS_SERVO_ARGS:-}"
# the reference view is taken 100 mm left of the scene's, so the keypoints gather in the right
# half of the image as in the paper's Figure 2: that is what makes the uniform centroid couple
reference="-100 0 0 0 0 0"
start4="20 0 40 0 0 25"
start6="30 -20 30 8 -8 30"
mkdir -p "$out"

# run NAME ARGS...: one siftvs_servo run; a run that does not converge is a result, a crash is not
run() {
  local name=$1 code=0
  shift
  echo "== $name"
  "$servo" --width 640 --height 480 --max-iterations 150 --reference "$reference" "$@" "${extra[@]}" \
    --out "$out/$name" || code=$?
  if ((code == 1)); then
    echo "   did not converge: see $out/$name/summary.json"
  elif ((code != 0)); then
    echo "   siftvs_servo failed with exit code $code" >&2
    exit "$code"
  fi
}

for scheme in coupled decoupled; do
  for controller in full one-to-one; do
    video=()
    [[ $scheme == decoupled && $controller == one-to-one ]] && video=(--video)
    run "katana4_${scheme}_${controller}" --scene katana --dof 4 --scheme "$scheme" --controller "$controller" \
      --depth-feature scale --initial "$start4" "${video[@]}"
    video=()
    [[ $scheme == decoupled && $controller == full ]] && video=(--video)
    run "free6_${scheme}_${controller}" --scene free --dof 6 --scheme "$scheme" --controller "$controller" \
      --depth-feature scale --initial "$start6" "${video[@]}"
  done
done
# the paper's mean scale leaves a depth bias the library's default depth feature (the keypoints'
# spread) does not: the 6DOF decoupled full-L run again with the default
run "free6_decoupled_full_spread" --scene free --dof 6 --scheme decoupled --controller full --initial "$start6"
for scheme in points moments; do
  run "katana4_${scheme}" --scene katana --dof 4 --scheme "$scheme" --initial "$start4"
  run "free6_${scheme}" --scene free --dof 6 --scheme "$scheme" --initial "$start6"
done

# the paper's coupled artefacts (x task error lagging its image error, a y disturbance) need the
# depth to converge slower than x: the same 4DOF pair with K_z = 1/3, the reference off-centre in x and y
for scheme in coupled decoupled; do
  echo "== slow depth: $scheme"
  code=0
  "$servo" --width 640 --height 480 --max-iterations 150 --reference "-100 -40 0 0 0 0" --scene katana --dof 4 \
    --scheme "$scheme" --controller one-to-one --depth-feature scale --initial "$start4" --feature-gains "1 1 0.333 1" \
    "${extra[@]}" \
    --out "$out/slow_z/katana4_${scheme}_one-to-one" || code=$?
  ((code <= 1)) || exit "$code"
done
/usr/bin/python3 scripts/paper_figures.py --results "$out/slow_z" --out "$out/figures/slow_z"

echo "== figure 2"
"$figure2" --out "$out/figure2.csv"
/usr/bin/python3 scripts/paper_figures.py --results "$out" --out "$out/figures"
echo
cat "$out/figures/results.md"
echo
echo "Figures: $out/figures/*.png; per run: $out/<run>/{log.csv,summary.json,task_error.png,image_error.png}"
