#!/usr/bin/env bash
# Writes the DDR paper's random-start sweep (sweeps/ddr_random_starts.yaml): does ddr-bounded
# reach the band from every start with M < 0, whatever the evader does (Theorem 1)?
#
#   scripts/ddr_sweep.sh --emit-sweep FILE [--runs N] [--seed S] [--dt DT]
#
# For every ρ ∈ {0.3, 0.5, 0.7} (V_p = 1, V_e = ρ) and b ∈ {0.5, 1, 2}, N random starts
# (default 10): L_I and L_goal uniform in (L_B* + ε, L_B* + ε + 2] with Remark 1's
# L_B* = max(L_o*, b) + ε and ε = 0.2 (the theorem's range), φ uniform, δ_I uniform over
# (−180°, 180°] among the values with M(L_I, δ_I) < 0, the evader somewhere in [−5, 5]².
# Each start is played against all three evaders: ddr-optimal (radial: 0, i.e. away while
# L > L_goal and toward while L < L_goal, the paper's pairing), ddr-random and
# ddr-adversary. The sweep is one zip entry per start and evader on worlds/ddr_decrease.yaml,
# recording the summary facts Theorem 1 speaks about (max_M < 0, overshoot < ε, left_band
# 0); `hunt batch` runs it and `hunt stats --table md --facts` tabulates it.
set -euo pipefail
cd "$(dirname "$0")/.."

runs=10 seed=1 dt=0.001 emit=""
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --dt) dt="$2"; shift 2 ;;
    --emit-sweep) emit="$2"; shift 2 ;;
    -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
    *) echo "ddr_sweep: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -n "$emit" ] || { echo "ddr_sweep: say --emit-sweep FILE (hunt batch runs the sweep)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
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
      print "  ddr: does ddr-bounded reach L_goal +- epsilon from every start with M < 0, whatever"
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
