#!/usr/bin/env bash
# Installs what Cipher needs, builds it, starts a planning server, plans a 16-robot rooms
# instance through it over Fast DDS (`cipher plan`, live progress), writes plan.yaml and plan.svg
# in the current folder, prints the summary and stops the server (SIGTERM: graceful, exit 0).
# Usage: scripts/demo.sh [INSTANCE]; CIPHER_DOMAIN picks the DDS domain (default 0).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/bootstrap.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" -j"$(nproc)" --target cipher cipher-server
instance="${1:-$root/../shared/instances/rooms/seeds/16/1.yaml}"
domain="${CIPHER_DOMAIN:-0}"

"$root/build/bin/cipher-server" --config "$root/config/server.yaml" --domain "$domain" &
server=$!
stop_server() {
  if kill -0 "$server" 2>/dev/null; then
    kill -TERM "$server"
    wait "$server" || echo "cipher-server exited with code $?" >&2
  fi
}
trap stop_server EXIT

status=0
"$root/build/bin/cipher" plan "$instance" --domain "$domain" -o plan.yaml --svg plan.svg || status=$?
stop_server
trap - EXIT
exit "$status"
