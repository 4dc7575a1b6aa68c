#!/usr/bin/env bash
# The LILCS robustness table of docs/results-lilcs.md: capture rate and median capture step
# over N seeds for each LILCS world, without and with wheel slip, for `lilcs` and (for
# contrast, when the build has it) the global-frame `bcsla`, on the same worlds.
#
#   scripts/lilcs_robustness.sh [--hunt PATH] [--seeds N] [--slip "0 0.05"] [--strategies "lilcs bcsla"]
#
# Defaults: ./build/release/hunt, 50 seeds (1..N), slip_sigma 0 and 0.05, both strategies.
# Prints a Markdown table on stdout (progress on stderr). Only `hunt run` is used, one
# episode at a time; every run is --reproducible, so the table is the same on every machine.
set -euo pipefail
cd "$(dirname "$0")/.."

hunt=./build/release/hunt
seeds=50
slips="0 0.05"
strategies="lilcs bcsla"
worlds="worlds/lilcs_sim1.yaml worlds/lilcs_sim2.yaml worlds/lilcs_sim3.yaml"
while [ $# -gt 0 ]; do
  case "$1" in
    --hunt) hunt="$2"; shift 2 ;;
    --seeds) seeds="$2"; shift 2 ;;
    --slip) slips="$2"; shift 2 ;;
    --strategies) strategies="$2"; shift 2 ;;
    --worlds) worlds="$2"; shift 2 ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
    *) echo "lilcs_robustness: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -x "$hunt" ] || { echo "lilcs_robustness: no hunt binary at $hunt (build first, or --hunt PATH)" >&2; exit 2; }

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# A strategy the build does not know (or that does not take slip_sigma) is reported, not run.
usable() {  # strategy world
  "$hunt" check "$2" --set "team.strategy=$1" --set "team.params.slip_sigma=0" >/dev/null 2>&1
}

echo "| world | strategy | slip_sigma | captured / runs | capture rate | median steps (captured) |"
echo "| --- | --- | --- | --- | --- | --- |"
for w in $worlds; do
  name="$(basename "$w" .yaml)"
  for s in $strategies; do
    if ! usable "$s" "$w"; then
      for sg in $slips; do
        echo "| $name | $s | $sg | (strategy not available in this build) | | |"
      done
      continue
    fi
    for sg in $slips; do
      : >"$tmp/steps"
      captured=0
      for seed in $(seq 1 "$seeds"); do
        out="$tmp/run"
        "$hunt" run "$w" --seed "$seed" --strategy "$s" --set "team.params.slip_sigma=$sg" \
          --quiet --reproducible --out "$out"
        # summary.json is written by the program itself (nlohmann::json, 2-space indent).
        if grep -q '"outcome": "captured"' "$out/summary.json"; then
          captured=$((captured + 1))
          sed -n 's/^  "capture_step": \([0-9]*\),$/\1/p' "$out/summary.json" >>"$tmp/steps"
        fi
      done
      median="$(sort -n "$tmp/steps" | awk '{v[NR] = $1} END {
        if (NR == 0) { print "-"; exit }
        if (NR % 2) print v[(NR + 1) / 2]; else printf "%g\n", (v[NR / 2] + v[NR / 2 + 1]) / 2 }')"
      rate="$(awk -v c="$captured" -v n="$seeds" 'BEGIN { printf "%.0f%%", 100 * c / n }')"
      echo "| $name | $s | $sg | $captured / $seeds | $rate | $median |"
      echo "lilcs_robustness: $name $s slip $sg done" >&2
    done
  done
done
