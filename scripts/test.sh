#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (GoogleTest through ctest).
# --sanitize also builds and runs the suite with AddressSanitizer + UBSan (debug preset).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh release
ctest --preset release
if [ "${1:-}" = "--sanitize" ]; then
  ./scripts/build.sh debug
  ctest --preset debug
fi
