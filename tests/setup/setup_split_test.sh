#!/usr/bin/env bash
# The main job's set-up installs none of the test rig: the whole dependency closure of
# `scripts/setup.sh --list main` (Depends and Pre-Depends, as apt-get install --no-install-recommends
# follows them) holds no package of `scripts/setup.sh --list test`, and the test rig's packages
# are not in the main list itself. Reads the apt cache only; installs nothing.
set -euo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
mapfile -t main < <(bash "$src/scripts/setup.sh" --list main)
mapfile -t rig < <(bash "$src/scripts/setup.sh" --list test)
[ ${#main[@]} -gt 5 ] && [ ${#rig[@]} -gt 5 ] || { echo "setup_split: the package lists are too short" >&2; exit 1; }
closure=$(apt-cache depends --recurse --no-recommends --no-suggests --no-conflicts --no-breaks \
            --no-replaces --no-enhances "${main[@]}" | grep -v '^ ' | tr -d '<>' | sort -u)
n=$(wc -l <<<"$closure")
[ "$n" -gt ${#main[@]} ] || { echo "setup_split: apt-cache gave no dependency closure ($n lines)" >&2; exit 1; }
bad=()
for p in "${rig[@]}"; do
  if grep -qx -- "$p" <<<"$closure"; then bad+=("$p"); fi
done
if [ ${#bad[@]} -gt 0 ]; then
  echo "setup_split: the main job's packages pull in the test rig's: ${bad[*]}" >&2
  exit 1
fi
echo "setup_split: ok (${#main[@]} main packages, a closure of $n, none of the ${#rig[@]} test-rig packages)"
