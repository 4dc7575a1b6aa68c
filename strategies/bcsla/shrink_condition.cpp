#include "strategies/bcsla/shrink_condition.h"

namespace hunt::bcsla {

bool angle_constraint(const std::vector<Member>& team, std::size_t leader, const Vec2& c_T) {
  const std::size_t n = team.size();
  const Vec2 u_i = (team[leader].p - c_T).normalized();
  double axis = angle_of(u_i);  // N odd: Σ_eveni := Σ_ci (step2_2)
  if (n % 2 == 0 && n >= 2) {
    // step2_1: l* = argmin_{l≠i} angle(C_T→P_r(i), C_T→P_r(l)), ties (kTieResolution) by id.
    std::size_t best = n;
    long long best_angle = 0;
    for (std::size_t l = 0; l < n; ++l) {
      if (l == leader) continue;
      const long long a = tie_key(angle_between(u_i, team[l].p - c_T));
      if (best == n || a < best_angle || (a == best_angle && team[l].id < team[best].id)) {
        best = l;
        best_angle = a;
      }
    }
    const Vec2 bisector = u_i + (team[best].p - c_T).normalized();  // docs/decisions.md A4
    // Opposite rays (only possible for N = 2) have no interior bisector: keep Σ_ci.
    if (bisector.norm() > 1e-12) axis = angle_of(bisector);
  }
  bool left = false, right = false;  // step2_4
  for (const Member& m : team) {
    const double g = polar_angle(c_T, axis, m.p);  // γ_m (step2_3)
    if (g >= kPi / 2.0 && g < kPi) left = true;
    if (g >= kPi && g < 1.5 * kPi) right = true;
  }
  return left && right;
}

bool distance_constraint(const std::vector<Member>& team, std::size_t leader, const Vec2& c_T,
                         double r_c, double threshold) {
  const Matching m = angular_matching(team, leader, c_T, r_c);  // step3_1
  for (std::size_t k = 0; k < team.size(); ++k)                 // step3_2, step3_3
    if (!((m.ideal[k] - team[k].p).norm() < threshold)) return false;
  return true;
}

bool shrink_condition(const std::vector<Member>& team, std::size_t leader, const Vec2& c_T,
                      double r_c, double threshold) {
  return angle_constraint(team, leader, c_T) &&
         distance_constraint(team, leader, c_T, r_c, threshold);
}

}  // namespace hunt::bcsla
