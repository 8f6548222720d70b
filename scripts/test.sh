#!/usr/bin/env bash
# Installs what Cipher needs, builds it three times and runs every test in each build: Release
# (the default compiler, g++), the planning core alone without Fast DDS, then clang with
# AddressSanitizer + UndefinedBehaviorSanitizer, which also builds the libFuzzer harnesses; each
# harness then runs a fixed number of executions.
# Fails on any test failure, sanitizer report or fuzzer finding. About 30 minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/bootstrap.sh
jobs=$(nproc)

echo "== Formatting (root .clang-format)"
git ls-files '*.cpp' '*.hpp' | xargs clang-format --dry-run -Werror

echo "== Shape: no source file over 800 lines, no function over 120 (outside tests)"
python3 scripts/check_shape.py

echo "== Release build and tests"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"

echo "== The planning core without Fast DDS (CIPHER_WITH_DDS=OFF, the DDS packages hidden from CMake)"
cmake -S . -B build-core -DCMAKE_BUILD_TYPE=Release -DCIPHER_WITH_DDS=OFF \
  -DCMAKE_DISABLE_FIND_PACKAGE_fastrtps=ON -DCMAKE_DISABLE_FIND_PACKAGE_fastcdr=ON >/dev/null
cmake --build build-core -j"$jobs"
ctest --test-dir build-core --output-on-failure -j"$jobs"

echo "== AddressSanitizer + UndefinedBehaviorSanitizer build (clang, with the fuzz harnesses) and tests"
# new_delete_type_mismatch=0: ASan reports a new-delete type mismatch inside Debian's
# libfastrtps 2.9 itself (in RTPSReader::~RTPSReader) whenever a DDS reader is deleted, a defect of
# the library, not of Cipher code. The DDS tests set the same option themselves
# (tests/dds/CMakeLists.txt); the CLI test (tests/cli/test_cli.sh) runs the ASan-built cipher and
# cipher-server, which need it too. Every other check stays on.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:halt_on_error=1:new_delete_type_mismatch=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# One clang build serves the sanitizer tests and the fuzz harnesses (CIPHER_FUZZ adds libFuzzer's
# coverage hooks): -O1 with line tables only compiles in about 13 minutes, against 28 for g++
# RelWithDebInfo plus 7 for a separate fuzz build. The benchmarks are built (and smoke-tested)
# in the Release build only.
CC=clang CXX=clang++ cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" -DCIPHER_SANITIZE=ON -DCIPHER_FUZZ=ON \
  -DCIPHER_BUILD_BENCH=OFF >/dev/null
cmake --build build-asan -j"$jobs"
ctest --test-dir build-asan --output-on-failure -j"$jobs"

echo "== libFuzzer harnesses (tests/fuzz/README.md)"
# Each harness runs a fixed number of executions on its committed seed corpus (new entries go to
# build-asan/corpus-new), bounded in time. Any crash, leak, timeout or sanitizer report fails CI
# (inputs in build-asan/artifacts).
CIPHER_FUZZ_BUILD=build-asan bash scripts/fuzz.sh --runs 10000 120
