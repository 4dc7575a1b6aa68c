// Leader selection (bcsla §4.2.3, step4_1..step4_3): candidates that split
// the other robots into two nearly equal groups, scored by d_lm with the k_as bonus for
// the current leader.
// Labels such as (A5c) are the decisions listed in docs/decisions.md.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "strategies/bcsla/angular_matching.h"

namespace hunt::bcsla {

// n_rl = #{φ_m ∈ [0, π)} and n_rr = #{φ_m ∈ [π, 2π)} of the other N − 1 robots in Σ_ci,
// φ_m = polar_angle(c_T, ψ_i, P_r(m)) compared with π as a raw double. O(N) for one robot.
struct SideCounts {
  int n_rl = 0;
  int n_rr = 0;
};
SideCounts side_counts(const std::vector<Member>& team, std::size_t i, const Vec2& c_T);

// step4_1: R_i is a candidate iff n_rl, n_rr ∈ [int((N−1)/2), int((N−1)/2) + 1]. O(N).
bool is_candidate(const std::vector<Member>& team, std::size_t i, const Vec2& c_T);
// Indices of all candidates, in team order. O(N log N) (through PolarIndex), equal to
// is_candidate over every robot.
std::vector<std::size_t> candidates(const std::vector<Member>& team, const Vec2& c_T);

// step4_2: d_lm = max_m |AM(R_c, r_sc)_m − P_r(m)|. O(N log N) for one candidate.
double d_lm(const std::vector<Member>& team, std::size_t c, const Vec2& c_T, double r_sc);

// The team's polar angles θ_m = angle_of(P_r(m) − c_T) sorted once (O(N log N)), so that
// every robot's side counts cost O(log N) and every candidate's d_lm O(N) (O(N log N) only
// when many robots share one rounded angle). Results are bit for bit those of side_counts,
// is_candidate and d_lm: φ_m = wrap_2pi(θ_m − ψ_i) with ψ_i = θ_i, and for a fixed ψ the
// classes below are monotone in θ_m (floating-point subtraction and addition are monotone),
// so each is a contiguous run of the sorted angles, found by binary search:
//   d = θ_m − ψ < 0: wrap_2pi gives d + 2π (rounded) — class 0 if < π (left), 1 if < 2π
//                    (right), 2 if it rounds up to 2π, which wrap_2pi maps to 0 (left);
//   d ∈ [0, 2π):     φ_m = d — class 3 if < π (left), 4 otherwise (right);
//   d = 2π:          (θ_m ≈ π, ψ ≈ −π) fmod gives 0 — class 5 (left).
// Within classes 0–1 and 3–4, φ_m is ascending along the sorted angles and 2 and 5 are 0,
// so AM's order (ascending rounded φ_m, ties by id, the leader first) is a merge of two
// sorted runs, with only runs of equal rounded φ_m sorted by id.
class PolarIndex {
 public:
  // `team` must outlive the index.
  PolarIndex(const std::vector<Member>& team, const Vec2& c_T);
  SideCounts side_counts(std::size_t i) const;
  bool is_candidate(std::size_t i) const;
  std::vector<std::size_t> candidates() const;
  // d_lm(team, c, c_T, r_sc). With `stop_above`, it may return early with a partial maximum
  // (a lower bound of d_lm) once tie_key of that exceeds *stop_above.
  double d_lm(std::size_t c, double r_sc, std::optional<long long> stop_above = std::nullopt) const;

 private:
  struct Runs {
    std::size_t b[6];  // b[k]: first sorted position of class ≥ k (b[0] = 0)
  };
  Runs runs(double psi) const;

  const std::vector<Member>& team_;
  Vec2 c_T_;
  std::vector<double> theta_;         // θ_m, in team order
  std::vector<std::size_t> sorted_;   // team indices by ascending θ
  std::vector<double> sorted_theta_;  // θ along sorted_
};

struct LeaderChoice {
  std::size_t leader = 0;        // index into team
  bool from_candidates = false;  // false: kept (no candidate) or the A5c fallback
  double score = 0.0;            // the winning d_lm (k_as applied when it is the current leader)
};

// step4_2..step4_3. `current` is the current leader's id, or none (first detection, or the
// leader failed and dropped out of `team`). The candidate with minimum d_lm (current leader:
// k_as·d_lm) wins, ties (within kTieResolution) by lowest id (A5d). No candidate: the current
// leader stays; when there is none (A5b, A5c), the minimum d_lm over every normal robot wins.
// `team` must not be empty. Cost: O(N log N) for the candidates, then d_lm (O(N)) per candidate —
// O(N²) per call when most robots are candidates, as on a besieging circle; the paper (§4.2.3)
// scores every candidate's matching. A candidate is dropped as soon as its partial d_lm already
// loses, which changes no result.
LeaderChoice select_leader(const std::vector<Member>& team, const Vec2& c_T, double r_sc,
                           double k_as, std::optional<int> current);

}  // namespace hunt::bcsla
