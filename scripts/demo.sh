#!/usr/bin/env bash
# Installs what Cipher needs, builds it, and plans a 16-robot rooms instance locally:
# writes plan.yaml and plan.svg in the current folder and prints the summary.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/bootstrap.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" -j"$(nproc)" --target cipher
instance="${1:-$root/../shared/instances/rooms/seeds/16/1.yaml}"
"$root/build/bin/cipher" plan "$instance" --local -o plan.yaml --svg plan.svg
