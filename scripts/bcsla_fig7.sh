#!/usr/bin/env bash
# Seed 000's Simulation 2 (Fig. 7): steps to capture against the initial distance d, for
# BCSLA, BCSLF, DSLA and DSLF in the two unbounded environments (worlds/bcsla_sim2_env1.yaml,
# sparse clutter; worlds/bcsla_sim2_env2.yaml, dense clutter).
#
#   scripts/bcsla_fig7.sh [--seeds N] [--d "3 5 ..."] [--envs "1 2"] [--strategies "..."]
#                         [--set KEY=VALUE]... [--jobs J] [--hunt PATH] [--out DIR]
#
# Every run is `hunt run worlds/bcsla_sim2_env<E>.yaml --strategy S --seed K
# --set evader.pose=[d,0,H] --quiet --reproducible`: the four robots start grouped around the
# origin, the evader at distance d on the +x axis. Its heading H = 180° + 18°·(K − 1)
# varies with the seed, so that the runs at small d — where the robots see the evader at
# once and nothing else is random — still differ. Defaults: d ∈ {3, 5, 7, 9, 11, 13, 15},
# 20 seeds (1..20), 2 jobs in parallel (the most this script allows). A run that has not
# captured by the world's max_steps (4000) is a failure, like a missing point in Fig. 7.
# --set is passed to every run (e.g. --set team.params.catch_exit=true).
#
# Output: DIR/results.csv (one row per run: env, strategy, d, seed, heading, outcome,
# steps, capture_step, first_seen_at, first_catch_at, leader_changes, catch_unseen_steps,
# elapsed_s — the process wall time of the run) and DIR/table.md (per environment: capture rate and
# median steps of the captured runs per approach and d; then the detection rate and the
# median steps from the first sighting to capture, which separate the search from the
# pursuit). Only summary.json is kept per run (DIR/runs/...); trace.csv is deleted.
set -euo pipefail
cd "$(dirname "$0")/.."

seeds=20 ds="3 5 7 9 11 13 15" envs="1 2" strategies="bcsla bcslf dsla dslf"
jobs=2 out=out/bcsla-fig7 hunt="" sets=""
while [ $# -gt 0 ]; do
  case "$1" in
    --seeds) seeds="$2"; shift 2 ;;
    --d) ds="$2"; shift 2 ;;
    --envs) envs="$2"; shift 2 ;;
    --strategies) strategies="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --hunt) hunt="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --set) sets="$sets --set $2"; shift 2 ;;
    -h|--help) sed -n '2,26p' "$0"; exit 0 ;;
    *) echo "bcsla_fig7: unknown option $1" >&2; exit 2 ;;
  esac
done
[ "$jobs" -ge 1 ] && [ "$jobs" -le 2 ] || { echo "bcsla_fig7: --jobs must be 1 or 2" >&2; exit 2; }
if [ -z "$hunt" ]; then
  [ -x build/release/hunt ] && hunt=build/release/hunt
fi
[ -n "$hunt" ] && [ -x "$hunt" ] || { echo "bcsla_fig7: no hunt binary (use --hunt PATH)" >&2; exit 2; }
mkdir -p "$out/runs"

# One run: env strategy d seed → one CSV row on stdout.
run_one() {
  local env=$1 s=$2 d=$3 seed=$4
  local h=$(( (180 + 18 * (seed - 1)) % 360 ))
  local dir="$OUT/runs/env${env}_${s}_d${d}_s${seed}"
  local t0 t1
  t0=$(date +%s%N)
  "$HUNT" run "worlds/bcsla_sim2_env${env}.yaml" --strategy "$s" --seed "$seed" \
    --set "evader.pose=[$d,0,$h]" $SETS --quiet --reproducible --out "$dir" ||
    { echo "bcsla_fig7: run failed: env $env $s d=$d seed=$seed" >&2; exit 255; }  # stops xargs
  t1=$(date +%s%N)
  rm -f "$dir/trace.csv"
  # summary.json has one key per line; the bcsla block's keys are unique in it.
  local f="$dir/summary.json"
  key() { sed -n "s/^ *\"$1\": *\"\{0,1\}\([^\",]*\)\"\{0,1\},\{0,1\}$/\1/p" "$f" | head -n 1; }
  printf '%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s\n' "$env" "$s" "$d" "$seed" "$h" \
    "$(key outcome)" "$(key steps)" "$(key capture_step)" "$(key first_seen_at)" \
    "$(key first_catch_at)" "$(key leader_changes)" "$(key catch_unseen_steps)" \
    "$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", (b - a) / 1e9 }')"
}
export -f run_one
export HUNT="$hunt" OUT="$out" SETS="$sets"

csv="$out/results.csv"
echo "env,strategy,d,seed,heading,outcome,steps,capture_step,first_seen_at,first_catch_at,leader_changes,catch_unseen_steps,elapsed_s" > "$csv"
for e in $envs; do for s in $strategies; do for d in $ds; do for k in $(seq 1 "$seeds"); do
  echo "$e $s $d $k"
done; done; done; done | xargs -P "$jobs" -n 4 bash -c 'run_one "$@"' _ > "$csv.rows"
sort -t, -k1,1n -k2,2 -k3,3n -k4,4n "$csv.rows" >> "$csv"
rm -f "$csv.rows"

# Aggregates per (env, strategy, d). Medians via sort (no gawk needed).
agg="$out/aggregate.csv"
{
  # runs, captured, seen
  awk -F, 'NR > 1 { k = $1 "," $2 "," $3; n[k]++; if ($6 == "captured") c[k]++;
                    if ($9 != "null" && $9 != "") s[k]++ }
           END { for (k in n) printf "%s,N,%d,%d,%d\n", k, n[k], c[k] + 0, s[k] + 0 }' "$csv"
  # median steps of captured runs (M) and median steps from first sighting to capture (P)
  for col in M P; do
    awk -F, -v col="$col" 'NR > 1 && $6 == "captured" {
           v = (col == "M") ? $8 : $8 - $9; print $1 "," $2 "," $3 "," v }' "$csv" |
      sort -t, -k1,1n -k2,2 -k3,3n -k4,4n |
      awk -F, -v col="$col" '{ k = $1 "," $2 "," $3 }
           k != last { if (last != "") emit(); last = k; m = 0 }
           { v[++m] = $4 }
           function emit() { med = (m % 2) ? v[(m + 1) / 2] : (v[m / 2] + v[m / 2 + 1]) / 2
                             printf "%s,%s,%g\n", last, col, med }
           END { if (last != "") emit() }'
  done
} | sort > "$agg.tmp"
echo "env,strategy,d,runs,captured,seen,capture_rate,median_steps,median_pursuit_steps" > "$agg"
awk -F, '{ k = $1 "," $2 "," $3 }
         $4 == "N" { runs[k] = $5; cap[k] = $6; seen[k] = $7; keys[k] = 1 }
         $4 == "M" { med[k] = $5 } $4 == "P" { pur[k] = $5 }
         END { for (k in keys) printf "%s,%d,%d,%d,%.2f,%s,%s\n", k, runs[k], cap[k], seen[k],
                 cap[k] / runs[k], (k in med) ? med[k] : "", (k in pur) ? pur[k] : "" }' "$agg.tmp" |
  sort -t, -k1,1n -k2,2 -k3,3n >> "$agg"
rm -f "$agg.tmp"

# Markdown: per environment, one row per d, one column per approach.
md="$out/table.md"
{
  echo "# Seed 000, Simulation 2 (Fig. 7): $seeds seeds per point, step cap = the world's max_steps${sets:+ (options:$sets)}"
  for e in $envs; do
    echo
    echo "## Environment $e (worlds/bcsla_sim2_env$e.yaml)"
    echo
    echo "Capture rate, and median steps to capture over the captured runs:"
    echo
    printf '| d |'; for s in $strategies; do printf ' %s |' "$s"; done; echo
    printf '| ---: |'; for s in $strategies; do printf ' ---: |'; done; echo
    for d in $ds; do
      printf '| %s |' "$d"
      for s in $strategies; do
        awk -F, -v e="$e" -v s="$s" -v d="$d" '$1 == e && $2 == s && $3 == d {
              printf " %d%% (%s) |", 100 * $7 + 0.5, ($8 == "") ? "-" : $8 }' "$agg"
      done
      echo
    done
    echo
    echo "Detection rate (the evader seen at least once), and median steps from the first sighting to capture:"
    echo
    printf '| d |'; for s in $strategies; do printf ' %s |' "$s"; done; echo
    printf '| ---: |'; for s in $strategies; do printf ' ---: |'; done; echo
    for d in $ds; do
      printf '| %s |' "$d"
      for s in $strategies; do
        awk -F, -v e="$e" -v s="$s" -v d="$d" '$1 == e && $2 == s && $3 == d {
              printf " %d%% (%s) |", 100 * $6 / $4 + 0.5, ($9 == "") ? "-" : $9 }' "$agg"
      done
      echo
    done
  done
  echo
  awk -F, 'NR > 1 { t += $13; n++ } END { if (n) printf "%d runs, mean wall time per run %.3f s (process, including start-up)\n", n, t / n }' "$csv"
} > "$md"
cat "$md"
