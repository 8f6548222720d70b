#!/usr/bin/env bash
# Usage: test_install.sh BUILD_DIR CONSUMER_SRC WORK_DIR INSTANCE [SANITIZE_FLAGS [CXX_COMPILER]]
# Installs BUILD_DIR into WORK_DIR/prefix, builds the consumer against it with find_package(cipher)
# (with the compiler that built the project: sanitizer runtimes of g++ and clang++ do not mix)
# and runs it on INSTANCE. Fails on any step.
set -euo pipefail
build=$1 consumer=$2 work=$3 instance=$4 flags=${5:-} compiler=${6:-c++}
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
test -f "$work/prefix/lib/cmake/cipher/cipherConfig.cmake"
test -f "$work/prefix/include/cipher/client/client.hpp"
test -f "$work/prefix/include/cipher/msg/cipher_planning.h"
test -x "$work/prefix/bin/cipher-server"
cmake -S "$consumer" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_CXX_COMPILER="$compiler" \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" > "$work/configure.log"
cmake --build "$work/build" -j2 > "$work/build.log"
out=$("$work/build/cipher_consumer" "$instance")
echo "$out"
grep -q "robots=4" <<< "$out"
grep -q "servers=0" <<< "$out"
echo "find_package(cipher) consumer: ok"
