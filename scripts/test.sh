#!/usr/bin/env bash
# Installs what is missing (the build's packages and the test rig: scripts/setup.sh --test), builds,
# checks the C++ style, and runs every test (GoogleTest and pytest through ctest).
# --sanitize also builds and runs the suite with AddressSanitizer + UBSan (debug preset).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh --test
./scripts/format.sh --check
./scripts/build.sh release -DHUNT_BUILD_TESTS=ON -DHUNT_BUILD_BENCH=ON -DHUNT_BUILD_PYTHON=ON
# ctest's `install` test uses the library as an outside project does (tests/install/).
ctest --preset release
# Beyond ctest: the Slurm example on a real one-node cluster (root: it starts the daemons),
# and GNU parallel with a killed and rerun shard.
if [ "$(id -u)" -eq 0 ]; then bash tests/cluster/slurm_test.sh --hunt build/release/hunt
else sudo bash tests/cluster/slurm_test.sh --hunt build/release/hunt; fi
bash tests/cluster/parallel_test.sh --hunt build/release/hunt
if [ "${1:-}" = "--sanitize" ]; then
  # One clang tree for the sanitizer suite and the libFuzzer targets: every fuzz target runs
  # for a few seconds from its corpus (longer runs: scripts/fuzz.sh 600).
  ./scripts/build.sh debug
  ./scripts/fuzz.sh --build build/debug 5
  ctest --preset debug
else
  ./scripts/fuzz.sh 5
fi
