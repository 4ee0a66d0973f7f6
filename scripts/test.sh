#!/usr/bin/env bash
# The test command. Installs missing Debian packages, builds with the `quick` preset (warnings as
# errors, -O1, no Google Benchmark programs: the whole ctest suite in under 10 minutes on 2 cores),
# installs the package, builds and runs the examples as external projects against it
# (find_package(siftvs)), imports the installed Python module and runs every test (pytest among them).
# With --all (what CI runs, .ci/run) the same with the `ci` preset (Release, -O3, the benchmark
# programs' smoke tests too), then the sanitizer suite (`debug` preset: AddressSanitizer and UBSan,
# a report fails its test) and every fuzz target for SIFTVS_FUZZ_SECONDS (default 30) seconds.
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

preset=quick
$all && preset=ci
cmake --preset "$preset"
cmake --build --preset "$preset"
cmake --install "build/$preset" --prefix "build/$preset-install"

# users' projects: only the installed package, none of the source tree
for example in servo_with_vpservo compare_with_point_ibvs servo_across_views servo_on_visp_robot pick_then_place; do
  cmake -S "examples/$example" -B "build/example-external/$preset/$example" -G Ninja \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$root/build/$preset-install"
  cmake --build "build/example-external/$preset/$example"
  "build/example-external/$preset/$example/$example"
done

# the Python module from the install tree, as a user imports it (Debian's interpreter: python3-numpy)
PYTHONPATH="$root/build/$preset-install/lib/python3/dist-packages" /usr/bin/python3 -c \
  "import siftvs; print('import siftvs', siftvs.__version__, 'from', siftvs.__file__)"

ctest --preset "$preset"
$all || exit 0

cmake --preset debug
cmake --build --preset debug
ctest --preset debug

scripts/fuzz.sh "${SIFTVS_FUZZ_SECONDS:-30}"
