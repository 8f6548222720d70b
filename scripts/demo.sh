#!/usr/bin/env bash
# Installs what Cipher needs, builds it, starts a planning server, plans a 16-robot rooms
# instance through it over Fast DDS (`cipher plan`, live progress), writes plan.yaml and plan.svg
# in the current folder, prints the summary and stops the server (SIGTERM: graceful, exit 0).
# Usage: scripts/demo.sh [--security] [INSTANCE]; CIPHER_DOMAIN picks the DDS domain (default 0).
# --security: the same with DDS-Security (authentication, access control, encryption): identities
# for the server and one client are made in a temporary folder (scripts/security/make-identities.sh)
# and both sides start with --security (docs/SECURITY.md).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
secure=0
if [ "${1:-}" = "--security" ]; then
  secure=1
  shift
fi
bash "$root/scripts/bootstrap.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" -j"$(nproc)" --target cipher cipher-server
instance="${1:-$root/../shared/instances/rooms/seeds/16/1.yaml}"
domain="${CIPHER_DOMAIN:-0}"
server_flags=()
client_flags=()
ids=""
if [ "$secure" = 1 ]; then
  ids="$(mktemp -d)"
  rmdir "$ids"
  bash "$root/scripts/security/make-identities.sh" "$ids" demo-client >/dev/null
  server_flags=(--security "$ids/server")
  client_flags=(--security "$ids/demo-client")
fi

"$root/build/bin/cipher-server" --config "$root/config/server.yaml" --domain "$domain" "${server_flags[@]}" &
server=$!
stop_server() {
  if kill -0 "$server" 2>/dev/null; then
    kill -TERM "$server"
    wait "$server" || echo "cipher-server exited with code $?" >&2
  fi
  if [ -n "$ids" ]; then rm -rf "$ids"; fi
}
trap stop_server EXIT

status=0
"$root/build/bin/cipher" plan "$instance" --domain "$domain" "${client_flags[@]}" -o plan.yaml --svg plan.svg ||
  status=$?
stop_server
trap - EXIT
exit "$status"
