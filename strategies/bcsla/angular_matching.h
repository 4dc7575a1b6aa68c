// Angular matching AM(R_i, r_sc) (bcsla §4.2.1): every normal robot's ideal
// position on a circle of radius r_sc around the evader centre C_T, robot R_i being the
// leader. r_sc stands for r_s (outflank, §4.3) or r_c (catch, §4.4).
// Labels such as (A3) are the decisions listed in docs/decisions.md.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "hunt/geometry.h"

namespace hunt::bcsla {

// A normal robot as the decision code needs it: its id and its centre P_r(m) (world frame).
struct Member {
  int id = 0;
  Vec2 p = Vec2::Zero();
};

// The index of the member with this id, if it is in the team (a failed robot is not).
std::optional<std::size_t> index_of(const std::vector<Member>& team, int id);

// Ties (A3, A5d) are decided on values rounded to this resolution (radians for angles,
// length units for distances), so that configurations equal up to floating-point rounding
// (symmetric ones, robots on one ray) still break ties by id.
constexpr double kTieResolution = 1e-9;
// The rounded value two quantities are compared by.
long long tie_key(double v);

// Polar angle of p in the frame with pole `pole` and polar axis angle `axis`, in [0, 2π)
// (φ_m of step1_2, γ_m of step2_3).
double polar_angle(const Vec2& pole, double axis, const Vec2& p);

struct Matching {
  std::vector<Vec2> ideal;  // P_w(x_n, y_n) each member takes, in the order of `team`
  std::vector<int> slot;    // the n of the point φ_n = 2πn/N each member takes (leader: 0)
};

// step1_1..step1_4: frame Σ_ci (pole C_T, axis along C_T→P_r(i)); φ_m of every member; N
// points φ_n = 2πn/N on the circle of radius r_sc; the k-th member by ascending φ_m takes
// point n = k. The leader always takes n = 0 (its own ray); equal φ_m (to within
// kTieResolution) are ranked by id (A3). `leader` indexes `team`, which must not be empty.
Matching angular_matching(const std::vector<Member>& team, std::size_t leader, const Vec2& c_T,
                          double r_sc);

// max_m |ideal_m − P_r(m)| for AM(R_i, r_sc): the d_lm of step4_2 (before the k_as bonus),
// and the largest distance of the distance constraint (step3_2).
double max_displacement(const std::vector<Member>& team, const Matching& m);

}  // namespace hunt::bcsla
