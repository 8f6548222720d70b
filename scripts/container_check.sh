#!/usr/bin/env bash
# The real container check (outside CI: it takes minutes): builds docker/Dockerfile with podman on a
# Debian 12 base image made by mmdebstrap from the Debian packages alone, then starts cipher-server
# from the image's root file system and plans a 16-robot instance through it from the host over
# DDS (UDP). `podman run` is refused by this kind of sandbox (crun cannot set rlimits), so the
# server runs under chroot in the mounted image instead; it shares the host's network, which is
# what the plan goes over. Needs root. Output: docker/README.md, "Container check".
# Usage: scripts/container_check.sh [INSTANCE]   (default ../shared/instances/rooms/seeds/16/1.yaml)
set -euo pipefail
cd "$(dirname "$0")/.."
instance=${1:-../shared/instances/rooms/seeds/16/1.yaml}
work=${CIPHER_CONTAINER_WORK:-/tmp/cipher-container}
domain=${CIPHER_CONTAINER_DOMAIN:-77}
mkdir -p "$work"

for tool in podman mmdebstrap; do
  if ! command -v "$tool" >/dev/null; then
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends podman mmdebstrap uidmap >/dev/null
  fi
done
# The sandbox refuses setrlimit: no default ulimits for the build's containers.
export CONTAINERS_CONF="$work/containers.conf"
printf '[containers]\ndefault_ulimits = []\n' >"$CONTAINERS_CONF"

echo "== base image localhost/debian:bookworm (mmdebstrap, minbase)"
if ! podman image exists localhost/debian:bookworm; then
  mmdebstrap --variant=minbase --quiet bookworm "$work/rootfs.tar"
  podman import --quiet "$work/rootfs.tar" localhost/debian:bookworm >/dev/null
fi

echo "== podman build (docker/Dockerfile)"
podman build --isolation chroot --build-arg BASE=localhost/debian:bookworm \
  --build-arg RUNTIME_BASE=localhost/debian:bookworm --ignorefile docker/Dockerfile.dockerignore \
  -f docker/Dockerfile -t localhost/cipher:check .
podman image ls localhost/cipher:check

echo "== cipher-server from the image (chroot), a plan from the host"
root=$(podman image mount localhost/cipher:check)
server=""
cleanup() {
  if [ -n "$server" ]; then kill -TERM "$server" 2>/dev/null || true; wait "$server" 2>/dev/null || true; fi
  umount "$root/proc" 2>/dev/null || true
  umount "$root/dev" 2>/dev/null || true
  podman image unmount localhost/cipher:check >/dev/null || true
}
trap cleanup EXIT
mount --bind /dev "$root/dev"
mount -t proc proc "$root/proc"
chroot --userspec=10001:10001 "$root" env CIPHER_DDS_PROFILES=/etc/cipher/dds/profiles.xml HOME=/tmp \
  /usr/local/bin/cipher-server --config /etc/cipher/server.yaml --domain "$domain" &
server=$!
build_dir=${CIPHER_BUILD_DIR:-build}
if [ ! -x "$build_dir/bin/cipher" ]; then
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build_dir" -j"$(nproc)" --target cipher
fi
"$build_dir/bin/cipher" plan "$instance" --domain "$domain" --udp --server-timeout 30 \
  -o "$work/plan.yaml"
"$build_dir/bin/cipher" validate "$instance" "$work/plan.yaml"
echo "container check passed: image localhost/cipher:check, plan $work/plan.yaml"
