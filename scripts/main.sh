#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs every shipped world,
# printing each summary. (The paper figures join here once `hunt figures` exists.)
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
echo "outputs in out/<world>/summary.json and out/<world>/trace.csv"
