#!/usr/bin/env bash
# Installs what hunt needs from Debian 12, only what is missing (idempotent).
set -euo pipefail
PKGS=(g++ cmake ninja-build pkg-config
      libbox2d-dev libeigen3-dev libosmesa6-dev libpng-dev zlib1g-dev
      libgtest-dev libbenchmark-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
      libfreetype-dev fonts-dejavu-core
      parallel)  # GNU parallel: sharded batches (tests and docs)
missing=()
for p in "${PKGS[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all dependencies present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
