#!/usr/bin/env bash
# The client library's public header must not bring Fast DDS (or the generated wire types, which
# bring Fast CDR) into its users' code: lists every header a file that includes only
# cipher/client/client.hpp pulls in, and fails if any of them is a Fast DDS, Fast CDR or
# generated-type header.
# Usage: check_header.sh CXX INCLUDE_DIR...
set -euo pipefail
cxx=$1
shift
flags=()
for dir in "$@"; do flags+=("-I$dir"); done
headers=$(echo '#include "cipher/client/client.hpp"' |
  "$cxx" -std=c++17 -fsyntax-only -H -x c++ "${flags[@]}" - 2>&1 >/dev/null | grep '^\.' || true)
if [ -z "$headers" ]; then
  echo "FAIL: no header list from $cxx (does cipher/client/client.hpp compile?)"
  exit 1
fi
dragged=$(echo "$headers" | grep -E '/(fastdds|fastrtps|fastcdr)/|cipher/msg/' || true)
if [ -n "$dragged" ]; then
  echo "FAIL: cipher/client/client.hpp includes DDS headers:"
  echo "$dragged" | head -20
  exit 1
fi
echo "ok: cipher/client/client.hpp includes $(echo "$headers" | wc -l) headers, none of Fast DDS, Fast CDR or the wire types"
