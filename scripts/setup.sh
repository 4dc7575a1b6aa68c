#!/usr/bin/env bash
# Installs what hunt needs from Debian 12, only what is missing (idempotent).
#   scripts/setup.sh          what the main job needs: build hunt, run worlds, draw the figures
#   scripts/setup.sh --test   that, and the test rig: GoogleTest, Google Benchmark, pytest and the
#                             Python module's build, clang (sanitizers, libFuzzer, clang-format),
#                             a one-node Slurm, GNU parallel, Chromium with Node and npm, and the
#                             browser tests' npm packages (puppeteer-core, pinned by
#                             tests/browser/package-lock.json, into tests/browser/node_modules)
#   scripts/setup.sh --list main|test   print one of the two package lists and install nothing
set -euo pipefail
cd "$(dirname "$0")/.."
test_rig=0
list=""
case "${1:-}" in
  "") ;;
  --test) test_rig=1 ;;
  --list) list="${2:-}" ;;
  *) echo "usage: scripts/setup.sh [--test | --list main|test]" >&2; exit 2 ;;
esac
# The main job (scripts/main.sh): the compiler and build tools, and the libraries hunt links.
MAIN_PKGS=(g++ cmake ninja-build pkg-config
           libbox2d-dev libeigen3-dev libosmesa6-dev libpng-dev zlib1g-dev
           libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
           libfreetype-dev fonts-dejavu-core
           nettle-dev)  # SHA-256 of a view page's script for its Content-Security-Policy
# The test rig (scripts/test.sh).
TEST_PKGS=(libgtest-dev libbenchmark-dev
           pybind11-dev python3-dev python3-numpy python3-pytest  # the Python module and its tests
           python3-cloudpickle python3-typing-extensions  # the RL suites' dependencies (tests/python)
           python3-venv python3-setuptools python3-wheel  # its offline `pip install .` (tests/python)
           parallel   # GNU parallel: sharded batches (tests/cluster, docs)
           clang-14 libclang-rt-14-dev clang-format-14  # sanitizers, libFuzzer (fuzz/), the style check
           munge slurmctld slurmd slurm-client  # a one-node Slurm: tests/cluster/slurm_test.sh
           chromium)  # headless browser: the `hunt view` page tests (tests/browser/)
case "$list" in
  "") ;;
  main) printf '%s\n' "${MAIN_PKGS[@]}"; exit 0 ;;
  test) printf '%s\n' "${TEST_PKGS[@]}" nodejs npm; exit 0 ;;
  *) echo "usage: scripts/setup.sh --list main|test" >&2; exit 2 ;;
esac
PKGS=("${MAIN_PKGS[@]}")
if [ "$test_rig" = 1 ]; then PKGS+=("${TEST_PKGS[@]}"); fi
missing=()
for p in "${PKGS[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
# Node.js and npm run the browser tests; any Node >= 18 does (Debian 12's nodejs is 18).
if [ "$test_rig" = 1 ]; then
  if ! command -v node >/dev/null 2>&1; then missing+=(nodejs); fi
  if ! command -v npm >/dev/null 2>&1; then missing+=(npm); fi
fi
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
[ "$test_rig" = 1 ] || exit 0
# puppeteer-core drives the Debian Chromium above: it downloads no browser of its own.
lock=tests/browser/package-lock.json
stamp=tests/browser/node_modules/.package-lock.json
if [ ! -f "$stamp" ] || [ "$lock" -nt "$stamp" ]; then
  echo "setup: installing the browser tests' npm packages (tests/browser/node_modules)"
  (cd tests/browser && PUPPETEER_SKIP_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error)
else
  echo "setup: browser test packages present"
fi
