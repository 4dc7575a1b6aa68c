// The conditions for the besieging circle to shrink (bcsla §4.2.2): the
// evader has entered the besieging circle iff the angle constraint and the distance
// constraint hold together, both evaluated for the current leader R_i.
// Labels such as (A4) are the decisions listed in docs/decisions.md.
#pragma once

#include <cstddef>
#include <vector>

#include "strategies/bcsla/angular_matching.h"

namespace hunt::bcsla {

// step2_1..step2_4. N even: the axis of Σ_eveni is the interior bisector of C_T→P_r(i) and
// C_T→P_r(l*), l* the robot at the smallest unsigned angle from the leader (ties by id; A4:
// the normalised bisector u_i + u_l*, not the vector average). N odd: Σ_eveni = Σ_ci. Holds
// iff some γ_k ∈ [π/2, π) and some γ_j ∈ [π, 3π/2).
bool angle_constraint(const std::vector<Member>& team, std::size_t leader, const Vec2& c_T);

// k_d(s_max − 3r): the distance-constraint threshold (step3_3; Table I: 0.75·2.4 = 1.8).
inline double distance_threshold(double k_d, double s_max, double r) {
  return k_d * (s_max - 3.0 * r);
}

// step3_1..step3_3: every robot is closer than `threshold` (strictly) to its AM(R_i, r_c) point.
bool distance_constraint(const std::vector<Member>& team, std::size_t leader, const Vec2& c_T,
                         double r_c, double threshold);

// esc3: the angle constraint and (evaluated only then) the distance constraint.
bool shrink_condition(const std::vector<Member>& team, std::size_t leader, const Vec2& c_T,
                      double r_c, double threshold);

}  // namespace hunt::bcsla
