// Leader selection (seed 000 §4.2.3, step4_1..step4_3; bcsla.md §7): candidates that split
// the other robots into two nearly equal groups, scored by d_lm with the k_as bonus for
// the current leader.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "strategies/bcsla/angular_matching.h"

namespace hunt::bcsla {

// n_rl = #{φ_m ∈ [0, π)} and n_rr = #{φ_m ∈ [π, 2π)} of the other N − 1 robots in Σ_ci.
struct SideCounts {
  int n_rl = 0;
  int n_rr = 0;
};
SideCounts side_counts(const std::vector<Member>& team, std::size_t i, const Vec2& c_T);

// step4_1: R_i is a candidate iff n_rl, n_rr ∈ [int((N−1)/2), int((N−1)/2) + 1].
bool is_candidate(const std::vector<Member>& team, std::size_t i, const Vec2& c_T);
// Indices of all candidates, in team order.
std::vector<std::size_t> candidates(const std::vector<Member>& team, const Vec2& c_T);

// step4_2: d_lm = max_m |AM(R_c, r_sc)_m − P_r(m)|.
double d_lm(const std::vector<Member>& team, std::size_t c, const Vec2& c_T, double r_sc);

struct LeaderChoice {
  std::size_t leader = 0;        // index into team
  bool from_candidates = false;  // false: kept (no candidate) or the A5c fallback
  double score = 0.0;            // the winning d_lm (k_as applied when it is the current leader)
};

// step4_2..step4_3. `current` is the current leader's id, or none (first detection, or the
// leader failed and dropped out of `team`). The candidate with minimum d_lm (current leader:
// k_as·d_lm) wins, ties (within kTieResolution) by lowest id (A5d). No candidate: the current leader stays; when
// there is none (A5b, A5c), the minimum d_lm over every normal robot wins. `team` must not
// be empty.
LeaderChoice select_leader(const std::vector<Member>& team, const Vec2& c_T, double r_sc,
                           double k_as, std::optional<int> current);

}  // namespace hunt::bcsla
