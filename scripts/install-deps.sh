#!/usr/bin/env bash
# Installs the Debian 12 packages siftvs needs, skipping those already present.
# Non-interactive; needs root (or sudo). Safe to run repeatedly.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libvisp-dev libopencv-dev libeigen3-dev
  libmujoco-dev libqhull-dev libosmesa6-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev
  clang-format-16 doxygen
  clang-16 libfuzzer-16-dev libclang-rt-16-dev libomp-16-dev
  python3 python3-matplotlib ffmpeg
  python3-dev pybind11-dev python3-numpy python3-pytest
  xvfb xauth
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
[[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
