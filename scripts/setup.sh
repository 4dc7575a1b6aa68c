#!/usr/bin/env bash
# Installs what hunt needs from Debian 12, only what is missing (idempotent), and the browser
# tests' npm packages (puppeteer-core, pinned by tests/browser/package-lock.json) into
# tests/browser/node_modules, which git ignores.
set -euo pipefail
cd "$(dirname "$0")/.."
PKGS=(g++ cmake ninja-build pkg-config
      libbox2d-dev libeigen3-dev libosmesa6-dev libpng-dev zlib1g-dev
      libgtest-dev libbenchmark-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
      libfreetype-dev fonts-dejavu-core
      parallel   # GNU parallel: sharded batches (tests and docs)
      clang-14 libclang-rt-14-dev  # libFuzzer + sanitizer runtimes: scripts/fuzz.sh (fuzz/)
      munge slurmctld slurmd slurm-client  # a one-node Slurm: tests/cluster/slurm_test.sh
      chromium  # headless browser: the `hunt view` page tests (tests/browser/)
      pybind11-dev python3-dev python3-numpy python3-pytest  # the Python module (python/, tests/python/)
      python3-venv python3-setuptools python3-wheel  # its offline `pip install .` (tests/python/test_pip_install.py)
      python3-cloudpickle python3-typing-extensions)  # what the RL conformance suites import (tests/python/test_env_conformance.py)
missing=()
for p in "${PKGS[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
# Node.js and npm run the browser tests; any Node >= 18 does (Debian 12's nodejs is 18).
if ! command -v node >/dev/null 2>&1; then missing+=(nodejs); fi
if ! command -v npm >/dev/null 2>&1; then missing+=(npm); fi
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all Debian packages present"
else
  echo "setup: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# puppeteer-core drives the Debian Chromium above: it downloads no browser of its own.
lock=tests/browser/package-lock.json
stamp=tests/browser/node_modules/.package-lock.json
if [ ! -f "$stamp" ] || [ "$lock" -nt "$stamp" ]; then
  echo "setup: installing the browser tests' npm packages (tests/browser/node_modules)"
  (cd tests/browser && PUPPETEER_SKIP_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error)
else
  echo "setup: browser test packages present"
fi
