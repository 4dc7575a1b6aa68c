#include "strategies/bcsla/dispersion_search.h"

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

IdIndex robot_index(const std::vector<RobotObs>& robots) {
  return IdIndex(robots, [](const RobotObs& r) { return r.id; });
}

std::optional<Vec2> nearest_seen_robot(const RobotObs& self, const std::vector<RobotObs>& normal,
                                       const IdIndex& index) {
  // Only the seen ids are walked; the winner is the smallest (distance, position in
  // `normal`), which is what a scan of `normal` in order keeping the first minimum gives.
  std::optional<std::size_t> best;
  double best_d = 0.0;
  for (const int id : self.sees_robots) {
    if (id == self.id) continue;
    const std::optional<std::size_t> k = index.find(id);
    if (!k) continue;  // not a normal robot (failed: it sends nothing)
    const double d = (normal[*k].pose.p - self.pose.p).norm();
    if (!best || d < best_d || (d == best_d && *k < *best)) {
      best = k;
      best_d = d;
    }
  }
  if (!best) return std::nullopt;
  return normal[*best].pose.p;
}

std::optional<Vec2> nearest_seen_robot(const RobotObs& self, const std::vector<RobotObs>& normal) {
  return nearest_seen_robot(self, normal, robot_index(normal));
}

}  // namespace hunt::bcsla
