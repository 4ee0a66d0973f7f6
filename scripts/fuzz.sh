#!/usr/bin/env bash
# Runs every libFuzzer target for SECONDS each (default 30) with AddressSanitizer and UBSan, after
# installing missing Debian packages and building the `fuzz` preset (clang-16). The corpus grows in
# build/fuzz/corpus/<target>; a crashing input is kept in build/fuzz/artifacts/ and fails the run.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]   (SIFTVS_FUZZ_RUNS=N: N inputs each instead of a time)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
seconds=${1:-30}
shift || true
targets=("$@")
((${#targets[@]})) || targets=(fuzz_moment_servo fuzz_features fuzz_texture fuzz_starts_file fuzz_memory_json)

scripts/install-deps.sh
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz

export ASAN_OPTIONS=halt_on_error=1:detect_leaks=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
declare -A max_len=([fuzz_moment_servo]=4096 [fuzz_features]=4096 [fuzz_texture]=8192 [fuzz_starts_file]=2048
  [fuzz_memory_json]=4096)
limit=(-max_total_time="$seconds")
[[ -n ${SIFTVS_FUZZ_RUNS:-} ]] && limit=(-runs="$SIFTVS_FUZZ_RUNS")
mkdir -p build/fuzz/artifacts
failed=()
for t in "${targets[@]}"; do
  corpus=build/fuzz/test/fuzz/corpus/$t
  mkdir -p "$corpus"
  log=build/fuzz/$t.log
  echo "== $t (${limit[*]})"
  if build/fuzz/test/fuzz/"$t" "${limit[@]}" -max_len="${max_len[$t]}" -timeout=10 -print_final_stats=1 \
    -artifact_prefix=build/fuzz/artifacts/"$t"- "$corpus" build/fuzz/test/fuzz/seeds/"$t" >"$log" 2>&1; then
    grep -E "^Done [0-9]+ runs|stat::number_of_executed_units|stat::peak_rss_mb" "$log" || tail -n 3 "$log"
  else
    failed+=("$t")
    tail -n 40 "$log"
  fi
done
if ((${#failed[@]})); then
  echo "fuzz: failures in ${failed[*]} (inputs in build/fuzz/artifacts/)" >&2
  exit 1
fi
echo "fuzz: no crash, hang, NaN or unbounded twist in ${targets[*]}"
