#!/usr/bin/env bash
# The test command: installs missing Debian packages, builds with the `ci` preset (warnings as
# errors), installs the package, builds and runs the examples as external projects against it
# (find_package(siftvs)), runs the whole ctest suite, then the sanitizer suite (`debug` preset:
# AddressSanitizer and UBSan, a report fails its test) and every fuzz target for
# SIFTVS_FUZZ_SECONDS (default 30) seconds.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

scripts/install-deps.sh

cmake --preset ci
cmake --build --preset ci
cmake --install build/ci --prefix build/ci-install

# users' projects: only the installed package, none of the source tree
for example in servo_with_vpservo compare_with_point_ibvs; do
  cmake -S "examples/$example" -B "build/example-external/$example" -G Ninja \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$root/build/ci-install"
  cmake --build "build/example-external/$example"
  "build/example-external/$example/$example"
done

ctest --preset ci

cmake --preset debug
cmake --build --preset debug
ctest --preset debug

scripts/fuzz.sh "${SIFTVS_FUZZ_SECONDS:-30}"
