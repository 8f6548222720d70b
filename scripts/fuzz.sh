#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz (build-fuzz: clang, -DCIPHER_FUZZ=ON, only the
# harnesses and the libraries they use) and runs them.
#
#   scripts/fuzz.sh [--runs N] [--keep] [SECONDS_PER_HARNESS] [HARNESS...]
#
# SECONDS_PER_HARNESS (default 300) bounds each run (-max_total_time); HARNESS names (e.g.
# `instance goal`; default: every tests/fuzz/*.cpp) pick the harnesses. --runs N stops each after
# N executions instead, starting from the committed seeds only (what CI does, scripts/test.sh;
# SECONDS_PER_HARNESS still bounds each).
# New corpus entries go to build-fuzz/corpus-new/HARNESS, not to the committed seeds in
# tests/fuzz/corpus/HARNESS, unless --keep is given: then what adds coverage is merged into the
# committed corpus at the end (libFuzzer -merge=1). Crash, leak, timeout and out-of-memory inputs
# go to build-fuzz/artifacts/HARNESS-*; the log of each run to build-fuzz/logs/HARNESS.log.
# Exits 1 when any harness found something.
set -euo pipefail
cd "$(dirname "$0")/.."

runs=""
keep=0
seconds=300
harnesses=()
while [ $# -gt 0 ]; do
  case "$1" in
    --runs)
      runs="$2"
      shift 2
      ;;
    --keep)
      keep=1
      shift
      ;;
    -h | --help)
      sed -n '2,17p' "$0"
      exit 0
      ;;
    *)
      if [ ${#harnesses[@]} -eq 0 ] && [[ "$1" =~ ^[0-9]+$ ]]; then
        seconds="$1"
      else
        harnesses+=("$1")
      fi
      shift
      ;;
  esac
done
if [ ${#harnesses[@]} -eq 0 ]; then
  for f in tests/fuzz/*.cpp; do harnesses+=("$(basename "$f" .cpp)"); done
fi

build="${CIPHER_FUZZ_BUILD:-build-fuzz}"  # the build directory (default build-fuzz)
targets=()
for h in "${harnesses[@]}"; do
  if [ ! -f "tests/fuzz/$h.cpp" ]; then
    echo "fuzz.sh: no harness '$h' (tests/fuzz/$h.cpp)" >&2
    exit 2
  fi
  targets+=("fuzz_$h")
done

# -O0: the fuzz build compiles all of cipher_core (admission needs every planner), and -O0 takes
# about half the compile time of -O1 with the sanitizers; the harnesses are fast enough at -O0.
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S . -B "$build" -DCIPHER_FUZZ=ON -DCIPHER_BUILD_TESTS=OFF \
    -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-O0 -gline-tables-only" >/dev/null
fi
start=$SECONDS
cmake --build "$build" -j"$(nproc)" --target "${targets[@]}"
echo "fuzz.sh: build took $((SECONDS - start)) s"

export ASAN_OPTIONS="${FUZZ_ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1}"
export UBSAN_OPTIONS="${FUZZ_UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
mkdir -p "$build/artifacts" "$build/logs"
failed=()
total_runs=0
for h in "${harnesses[@]}"; do
  seeds="tests/fuzz/corpus/$h"
  scratch="$build/corpus-new/$h"
  # A fixed number of runs (CI) starts from the committed seeds alone, every time.
  if [ -n "$runs" ]; then rm -rf "$scratch"; fi
  mkdir -p "$scratch" "$seeds"
  log="$build/logs/$h.log"
  args=(-max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1
        -artifact_prefix="$build/artifacts/$h-")
  if [ -n "$runs" ]; then args+=(-runs="$runs"); fi
  start=$SECONDS
  # The first directory receives the new entries: the scratch one, never the committed seeds.
  if "$build/bin/fuzz_$h" "${args[@]}" "$scratch" "$seeds" >"$log" 2>&1; then
    done_runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
    total_runs=$((total_runs + done_runs))
    echo "fuzz.sh: $h: $done_runs executions in $((SECONDS - start)) s, ok"
  else
    failed+=("$h")
    echo "fuzz.sh: $h FAILED after $((SECONDS - start)) s (log $log, inputs $build/artifacts/$h-*):"
    grep -E -A40 '^==[0-9]+==|runtime error|deadly signal|terminate called|Test unit written' "$log" | head -80
  fi
  if [ "$keep" -eq 1 ]; then
    "$build/bin/fuzz_$h" -merge=1 "$seeds" "$scratch" >>"$log" 2>&1
  fi
done
echo "fuzz.sh: $total_runs executions in total"
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz.sh: findings in: ${failed[*]}" >&2
  exit 1
fi
