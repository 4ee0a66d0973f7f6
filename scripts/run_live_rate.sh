#!/usr/bin/env bash
# siftvs_live's frame rate on a recorded 640x480 sequence, headless, as a user replays a video:
# renders the poster scene (siftvs_render) along an approach from 40 -30 60 mm, 10 -8 50 deg off the goal
# that shrinks by 3 % a frame (FRAMES frames), then runs
#   siftvs_live --video frame%04d.png --reference reference.png --robot none --headless --log OUT/log.csv
# and keeps its output (OUT/stdout.txt: the frames per second and the paths; OUT/log.csv: per frame, path and
# rate_hz). The rendered frames go to a temporary directory.
# Usage: scripts/run_live_rate.sh [OUT_DIR] [FRAMES]   (default: results/live_rate 300)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
out=${1:-results/live_rate}
frames=${2:-300}
scripts/install-deps.sh
cmake --preset release
cmake --build --preset release --target siftvs_live siftvs_render
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
render=build/release/apps/siftvs_render/siftvs_render
"$render" --scene poster --width 640 --height 480 --out "$work/reference.png"
for ((k = 1; k <= frames; ++k)); do
  pose=$(python3 -c "s = 0.97 ** $k; print(' '.join('%.6f' % (v * s) for v in (40, -30, 60, 10, -8, 50)))")
  "$render" --scene poster --width 640 --height 480 --pose "$pose" --out "$(printf '%s/frame%04d.png' "$work" "$k")"
done
build/release/apps/siftvs_live/siftvs_live --video "$work/frame%04d.png" --reference "$work/reference.png" \
  --fx 502.3 --fy 502.3 --u0 319.5 --v0 239.5 --desired-depth 0.6 --robot none --headless \
  --log "$out/log.csv" | tee "$out/stdout.txt" || status=$?
# a dry run on a video ends at its last frame: exit status 3 ("the input ended"), not a failure
[[ ${status:-0} == 3 ]] || { echo "run_live_rate: siftvs_live exited with ${status:-0}, not 3" >&2; exit 1; }
git rev-parse --short HEAD > "$out/commit.txt" 2>/dev/null || true
