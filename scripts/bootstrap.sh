#!/usr/bin/env bash
# Installs every Debian package Cipher needs to build, test and run.
# Idempotent: when everything is present it prints nothing and changes nothing.
set -euo pipefail

PACKAGES=(
  cmake g++ make pkg-config git
  libompl-dev libeigen3-dev libboost-dev libboost-serialization-dev libboost-filesystem-dev
  libboost-system-dev libode-dev
  libspdlog-dev libfmt-dev libyaml-cpp-dev libcli11-dev
  libgtest-dev libgmock-dev googletest
  libfastrtps-dev libfastcdr-dev fastddsgen libssl-dev
  librsvg2-bin clang-format python3  # python3: scripts/check_shape.py
  clang libclang-rt-14-dev  # the fuzz build (scripts/fuzz.sh): clang-14 only recommends libFuzzer
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  SUDO="sudo"
fi

echo "bootstrap: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "bootstrap: done"
