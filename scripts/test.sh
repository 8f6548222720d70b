#!/usr/bin/env bash
# Installs what Cipher needs, builds it twice (Release, and with AddressSanitizer +
# UndefinedBehaviorSanitizer) and runs every test in both builds, then builds the libFuzzer
# harnesses (clang) and runs each for a fixed number of executions. Fails on any test failure,
# sanitizer report or fuzzer finding.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/bootstrap.sh
jobs=$(nproc)

echo "== Formatting (root .clang-format)"
git ls-files '*.cpp' '*.hpp' | xargs clang-format --dry-run -Werror

echo "== Release build and tests"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"

echo "== AddressSanitizer + UndefinedBehaviorSanitizer build and tests"
# new_delete_type_mismatch=0: ASan reports a new-delete type mismatch inside Debian's
# libfastrtps 2.9 itself (in RTPSReader::~RTPSReader) whenever a DDS reader is deleted, a defect of
# the library, not of Cipher code. The DDS tests set the same option themselves
# (tests/dds/CMakeLists.txt); the CLI test (tests/cli/test_cli.sh) runs the ASan-built cipher and
# cipher-server, which need it too. Every other check stays on.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:halt_on_error=1:new_delete_type_mismatch=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCIPHER_SANITIZE=ON >/dev/null
cmake --build build-asan -j"$jobs"
ctest --test-dir build-asan --output-on-failure -j"$jobs"

echo "== libFuzzer harnesses (clang, ASan + UBSan; tests/fuzz/README.md)"
# build-fuzz builds only the harnesses and the libraries they use; each harness runs a fixed
# number of executions on its committed seed corpus (new entries go to build-fuzz/corpus-new),
# bounded in time. Any crash, leak, timeout or sanitizer report fails CI (inputs in
# build-fuzz/artifacts).
bash scripts/fuzz.sh --runs 10000 120
