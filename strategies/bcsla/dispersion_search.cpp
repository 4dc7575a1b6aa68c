#include "strategies/bcsla/dispersion_search.h"

#include <algorithm>

#include "strategies/safety_motion.h"

namespace hunt::bcsla {

Vec2 dispersion_direction(const Vec2& p_c, double heading, const std::optional<Vec2>& p_near,
                          double tau, Rng& rng) {
  if (p_near) {
    const Vec2 away = p_c - *p_near;
    if (away.norm() > 0.0) return away / away.norm();  // eq. 1, b1 = 1
  }
  return unit(heading + random_turn(tau, rng));  // eq. 1, b1 = 0: Rot(−τ·sig_ρ)[x_d, y_d]
}

std::optional<Vec2> nearest_seen_robot(const RobotObs& self, const std::vector<RobotObs>& normal) {
  std::optional<Vec2> best;
  double best_d = 0.0;
  for (const RobotObs& o : normal) {
    if (o.id == self.id) continue;
    if (std::find(self.sees_robots.begin(), self.sees_robots.end(), o.id) == self.sees_robots.end())
      continue;
    const double d = (o.pose.p - self.pose.p).norm();
    if (!best || d < best_d) {
      best = o.pose.p;
      best_d = d;
    }
  }
  return best;
}

}  // namespace hunt::bcsla
