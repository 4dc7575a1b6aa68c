#!/usr/bin/env bash
# The main job: installs what is missing (the build's packages only: scripts/setup.sh), builds the
# command line, runs every shipped world, then regenerates the reproduced paper figures into
# out/figures. The tests, benchmarks and the Python module are built by scripts/test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh release -DHUNT_BUILD_TESTS=OFF -DHUNT_BUILD_BENCH=OFF -DHUNT_BUILD_PYTHON=OFF
mkdir -p out
for w in worlds/*.yaml; do
  name="$(basename "$w" .yaml)"
  echo "== $w"
  ./build/release/hunt run "$w" --out "out/$name"
done
./build/release/hunt figures --out out/figures
echo "runs in out/<world>/ (summary.json, trace.csv); figures in out/figures/index.html"
