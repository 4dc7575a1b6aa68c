#!/usr/bin/env bash
# Seed 002's random-start sweep: does ddr-bounded reach the band from every start with
# M < 0, whatever the evader does (Theorem 1)?
#
#   scripts/ddr_sweep.sh [--runs N] [--seed S] [--dt DT] [--jobs J] [--hunt PATH] [--out DIR]
#   scripts/ddr_sweep.sh --emit-sweep FILE [--runs N] [--seed S] [--dt DT]
#
# For every ρ ∈ {0.3, 0.5, 0.7} (V_p = 1, V_e = ρ) and b ∈ {0.5, 1, 2}, N random starts
# (default 10): L_I and L_goal uniform in (L_B* + ε, L_B* + ε + 2] with Remark 1's
# L_B* = max(L_o*, b) + ε and ε = 0.2 (the theorem's range), φ uniform, δ_I uniform over
# (−180°, 180°] among the values with M(L_I, δ_I) < 0, the evader somewhere in [−5, 5]².
# Each start is played against all three evaders: ddr-optimal (radial: 0, i.e. away while
# L > L_goal and toward while L < L_goal, the paper's pairing), ddr-random and
# ddr-adversary. Every run is `hunt run worlds/ddr_decrease.yaml` with --set overrides.
#
# Output: DIR/results.csv (one row per run) and DIR/table.md (one row per ρ, b, evader):
# the fraction that reached the band, the fraction that ended goal_reached, the largest M
# seen at any tick (must be < 0), the worst overshoot past L_goal (must stay below ε) and
# how many runs left the band after entering it (must be 0). Exit status 1 if any fails.
#
# --emit-sweep FILE writes the same starts as a `hunt batch` sweep instead of running them
# (sweeps/ddr_random_starts.yaml is `--emit-sweep sweeps/ddr_random_starts.yaml`): one zip
# entry per start and evader, the summary facts above as recorded columns of results.csv.
set -euo pipefail
cd "$(dirname "$0")/.."

runs=10 seed=1 dt=0.001 jobs=1 out=out/ddr_sweep hunt="" emit=""
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --dt) dt="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --hunt) hunt="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --emit-sweep) emit="$2"; shift 2 ;;
    -h|--help) sed -n '2,25p' "$0"; exit 0 ;;
    *) echo "ddr_sweep: unknown option $1" >&2; exit 2 ;;
  esac
done
if [ -z "$hunt" ]; then
  hunt=build/release/hunt
fi
if [ -n "$emit" ]; then out=$(mktemp -d); trap 'rm -rf "$out"' EXIT; fi
mkdir -p "$out/runs"
max_steps=$(awk -v dt="$dt" 'BEGIN { printf "%d", 60.0 / dt + 0.5 }')  # 60 s of play

# The starts, one line each: id rho b L_I L_goal delta_deg phi_deg xe ye (same for every evader).
awk -v runs="$runs" -v seed="$seed" '
  function M(L, d, rho, b,   k) { k = b / L
    return rho * sqrt(1 + 2 * k * (sin(d) < 0 ? -sin(d) : sin(d)) + k * k) - (cos(d) < 0 ? -cos(d) : cos(d)) }
  BEGIN {
    srand(seed); pi = atan2(0, -1); eps = 0.2
    split("0.3 0.5 0.7", R, " "); split("0.5 1 2", B, " ")
    for (i = 1; i <= 3; i++) for (j = 1; j <= 3; j++) for (n = 1; n <= runs; n++) {
      rho = R[i]; b = B[j]
      Lo = rho * b / sqrt(1 - rho * rho); if (Lo < b) Lo = b        # Remark 1
      lo = Lo + eps + eps                                           # L_B* + eps
      LI = lo + 0.01 + 1.99 * rand(); LG = lo + 0.01 + 1.99 * rand()
      do { d = -pi + 2 * pi * rand() } while (!(M(LI, d, rho, b) < 0))
      phi = -pi + 2 * pi * rand(); xe = -5 + 10 * rand(); ye = -5 + 10 * rand()
      printf "r%s_b%s_%02d %s %s %.12g %.12g %.12g %.12g %.12g %.12g\n",
             rho, b, n, rho, b, LI, LG, d * 180 / pi, phi * 180 / pi, xe, ye
    }
  }' > "$out/starts.txt"

if [ -n "$emit" ]; then
  awk -v runs="$runs" -v seed="$seed" -v dt="$dt" -v max_steps="$max_steps" '
    function pose(L, phi, d, xe, ye,   r) { r = atan2(0, -1) / 180
      return sprintf("[%.12g, %.12g, %.12g]", xe + L * cos(phi * r), ye + L * sin(phi * r), phi + d) }
    BEGIN { split("ddr-optimal ddr-random ddr-adversary", E, " ") }
    { for (e = 1; e <= 3; e++) { n++
        ev[n] = E[e]; par[n] = E[e] == "ddr-optimal" ? "{radial: 0}" : "{}"
        rp[n] = pose($4, $7, $6, $8, $9); ep[n] = sprintf("[%.12g, %.12g, 0]", $8, $9)
        lg[n] = sprintf("%.12g", $5); b[n] = $3; rho[n] = $2 } }
    function col(key, a,   i) { print "  " key ":"; for (i = 1; i <= n; i++) print "    - " a[i] }
    END {
      print "name: ddr-random-starts"
      print "description: >-"
      print "  Seed 002: does ddr-bounded reach L_goal +- epsilon from every start with M < 0, whatever"
      print "  the evader does (Theorem 1)? " runs " random starts for each rho in {0.3, 0.5, 0.7} (evader v_max,"
      print "  V_p = 1) and b in {0.5, 1, 2}, each against ddr-optimal (radial 0: away while L > L_goal,"
      print "  toward below), ddr-random and ddr-adversary. Written by"
      print "  scripts/ddr_sweep.sh --emit-sweep (--runs " runs " --seed " seed " --dt " dt "); the recorded"
      print "  facts are summary.json ddr entries: max_M must stay < 0, overshoot < epsilon, left_band 0."
      print "world: ../worlds/ddr_decrease.yaml"
      print "set: [dt=" dt ", max_steps=" max_steps "]"
      print "zip:"
      col("evader.strategy", ev); col("evader.params", par); col("evader.v_max", rho); col("robots[0].b", b)
      col("robots[0].pose", rp); col("evader.pose", ep); col("team.params.L_goal", lg)
      print "seeds: [1]"
      print "record: [ddr.M_initial, ddr.max_M, ddr.band_time, ddr.L_final, ddr.submotions, ddr.overshoot, ddr.left_band, ddr.goal_time]"
    }' "$out/starts.txt" > "$emit.tmp.$$"
  mv "$emit.tmp.$$" "$emit"
  echo "ddr_sweep: wrote $(( $(wc -l < "$out/starts.txt") * 3 )) episodes to $emit" >&2
  exit 0
fi
[ -n "$hunt" ] && [ -x "$hunt" ] || { echo "ddr_sweep: no hunt binary (use --hunt PATH)" >&2; exit 2; }

run_one() {  # id rho b LI LG delta phi xe ye evader
  local id=$1 rho=$2 b=$3 LI=$4 LG=$5 d=$6 phi=$7 xe=$8 ye=$9 ev=${10}
  local pose params dir="$out/runs/${id}_$ev"
  pose=$(awk -v L="$LI" -v phi="$phi" -v d="$d" -v xe="$xe" -v ye="$ye" 'BEGIN {
    r = atan2(0, -1) / 180; printf "[%.12g,%.12g,%.12g]", xe + L * cos(phi * r), ye + L * sin(phi * r), phi + d }')
  if [ "$ev" = ddr-optimal ]; then params='{radial: 0}'; else params='{}'; fi
  "$hunt" run worlds/ddr_decrease.yaml --quiet --reproducible --out "$dir" \
    --set "evader.strategy=$ev" --set "evader.params=$params" --set "dt=$dt" \
    --set "max_steps=$max_steps" --set "evader.v_max=$rho" --set "robots[0].b=$b" \
    --set "robots[0].pose=$pose" --set "evader.pose=[$xe,$ye,0]" --set "team.params.L_goal=$LG" \
    >/dev/null
  rm -f "$dir/trace.csv"  # the summary is what the table needs
  # One CSV row from summary.json (nlohmann's dump(2): one "key": value per line).
  awk -v id="$id" -v ev="$ev" -v rho="$rho" -v b="$b" -v LI="$LI" -v LG="$LG" -v d="$d" '
    { gsub(/[",]/, ""); v[$1] = $2 }
    END { printf "%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s\n", id, ev, rho, b, LI, LG, d,
          v["outcome:"], v["M_initial:"], v["max_M:"], v["band_time:"], v["L_final:"], v["submotions:"],
          v["overshoot:"], v["left_band:"], v["goal_time:"] }' "$dir/summary.json"
}
export -f run_one
export out hunt dt max_steps

header="id,evader,rho,b,L_I,L_goal,delta_I_deg,outcome,M_initial,max_M,band_time,L_final,submotions,overshoot,left_band,goal_time"
total=$(( $(wc -l < "$out/starts.txt") * 3 ))
echo "ddr_sweep: $total runs (dt = $dt s, $jobs at a time) with $hunt" >&2
{
  echo "$header"
  while read -r line; do
    for ev in ddr-optimal ddr-random ddr-adversary; do echo "$line $ev"; done
  done < "$out/starts.txt" |
    xargs -P "$jobs" -L 1 bash -c 'run_one "$@"' _ | sort
} > "$out/results.csv"

# One table row per (rho, b, evader).
awk -F, -v eps=0.2 '
  NR == 1 { next }
  { k = $3 "|" $4 "|" $2; n[k]++
    if ($11 != "null") band[k]++
    if ($8 == "goal_reached") goal[k]++
    if (!(k in mM) || $10 + 0 > mM[k]) mM[k] = $10 + 0
    if (!(k in os) || $14 + 0 > os[k]) os[k] = $14 + 0
    left[k] += $15
    sm[k] += $13; if ($16 != "null") { gt[k] += $16; ng[k]++ }
    order[k] = NR }
  END {
    print "| rho | b | evader | runs | reached band | goal_reached | max M (all ticks) | worst overshoot | left band after entry | mean sub-motions | mean time to goal (s) |"
    print "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
    split("0.3 0.5 0.7", R, " "); split("0.5 1 2", B, " "); split("ddr-optimal ddr-random ddr-adversary", E, " ")
    for (i = 1; i <= 3; i++) for (j = 1; j <= 3; j++) for (e = 1; e <= 3; e++) {
      k = R[i] "|" B[j] "|" E[e]; if (!(k in n)) continue
      printf "| %s | %s | %s | %d | %d/%d | %d/%d | %.4f | %.2g | %d | %.1f | %s |\n", R[i], B[j], E[e], n[k],
             band[k], n[k], goal[k], n[k], mM[k], os[k], left[k], sm[k] / n[k], ng[k] ? sprintf("%.2f", gt[k] / ng[k]) : "-"
      N += n[k]; NB += band[k]; NG += goal[k]; if (mM[k] > MM || N == n[k]) MM = mM[k]
      if (os[k] > OS) OS = os[k]; LB += left[k] }
    printf "| all | | | %d | %d/%d | %d/%d | %.4f | %.2g | %d | | |\n", N, NB, N, NG, N, MM, OS, LB
    if (NB < N || MM >= 0 || OS >= eps || LB > 0) { print "\nddr_sweep: THE GUARANTEE FAILED SOMEWHERE" > "/dev/stderr"; exit 1 }
  }' "$out/results.csv" > "$out/table.md" || status=1
cat "$out/table.md"
echo "ddr_sweep: $out/results.csv, $out/table.md" >&2
exit "${status:-0}"
