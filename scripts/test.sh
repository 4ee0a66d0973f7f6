#!/usr/bin/env bash
# The test command. Installs missing Debian packages, builds with the `ci` preset (warnings as
# errors), installs the package, builds and runs the examples as external projects against it
# (find_package(siftvs)) and runs the whole ctest suite.
# With --all (what CI runs, .ci/run) it then runs the sanitizer suite (`debug` preset:
# AddressSanitizer and UBSan, a report fails its test) and every fuzz target for
# SIFTVS_FUZZ_SECONDS (default 30) seconds.
# Usage: scripts/test.sh [--all]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
all=false
case "${1:-}" in
"") ;;
--all) all=true ;;
*)
  echo "usage: scripts/test.sh [--all]   (unknown argument '$1')" >&2
  exit 2
  ;;
esac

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
$all || exit 0

cmake --preset debug
cmake --build --preset debug
ctest --preset debug

scripts/fuzz.sh "${SIFTVS_FUZZ_SECONDS:-30}"
