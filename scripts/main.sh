#!/usr/bin/env bash
# The main job: installs what is missing, builds, runs every shipped world (printing
# each summary), then regenerates the reproduced paper figures into out/figures.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh release
mkdir -p out
for w in worlds/*.yaml; do
  name="$(basename "$w" .yaml)"
  echo "== $w"
  ./build/release/hunt run "$w" --out "out/$name"
done
./build/release/hunt figures --out out/figures
echo "runs in out/<world>/ (summary.json, trace.csv); figures in out/figures/index.html"
