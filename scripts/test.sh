#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (GoogleTest through ctest).
# --sanitize also builds and runs the suite with AddressSanitizer + UBSan (debug preset).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh release
ctest --preset release
# Beyond ctest: the Slurm example on a real one-node cluster (root: it starts the daemons),
# GNU parallel with a killed and rerun shard, and every fuzz target for a few seconds
# (scripts/fuzz.sh; longer runs: scripts/fuzz.sh 600).
if [ "$(id -u)" -eq 0 ]; then bash tests/cluster/slurm_test.sh --hunt build/release/hunt
else sudo bash tests/cluster/slurm_test.sh --hunt build/release/hunt; fi
bash tests/cluster/parallel_test.sh --hunt build/release/hunt
./scripts/fuzz.sh 5
if [ "${1:-}" = "--sanitize" ]; then
  ./scripts/build.sh debug
  ctest --preset debug
fi
