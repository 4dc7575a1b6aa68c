#include "strategies/lilcs/catch_condition.h"

#include <limits>

namespace hunt::lilcs {

std::vector<Vec2> catch_group(const Neighbourhood& n, double x_near) {
  std::vector<Vec2> g{n.self};
  for (const Neighbour& r : n.gamma)
    if ((r.p - n.evader).norm() <= x_near) g.push_back(r.p);
  return g;
}

Vec2 base_axis(const std::vector<Vec2>& group, const Vec2& evader, size_t base) {
  const Vec2 ub = (group[base] - evader).normalized();
  if (group.size() % 2 == 1) return ub;  // odd: along E→R_base
  // Even: R_near minimises the unsigned angle ∠(R_base, E, R_j); the first wins a tie.
  size_t near = base;
  double best = std::numeric_limits<double>::infinity();
  for (size_t j = 0; j < group.size(); ++j) {
    if (j == base) continue;
    const double a = angle_between(group[base] - evader, group[j] - evader);
    if (a < best) {
      best = a;
      near = j;
    }
  }
  const Vec2 bis = ub + (group[near] - evader).normalized();
  // Opposite rays have no interior bisector; take the perpendicular on R_base's left.
  if (bis.norm() < 1e-12) return rotate(ub, kPi / 2.0);
  return bis.normalized();
}

std::vector<double> base_angles(const std::vector<Vec2>& group, const Vec2& evader, size_t base) {
  const double axis = angle_of(base_axis(group, evader, base));
  std::vector<double> lambda;
  lambda.reserve(group.size());
  for (const Vec2& r : group) lambda.push_back(wrap_2pi(angle_of(r - evader) - axis));
  return lambda;
}

bool rear_quadrants_covered(const std::vector<double>& lambda) {
  bool second = false, third = false;
  for (double a : lambda) {
    if (a >= kPi / 2.0 && a < kPi) second = true;
    if (a >= kPi && a < 1.5 * kPi) third = true;
  }
  return second && third;
}

CatchJudgement judge_catch(const Neighbourhood& n, double x_near) {
  CatchJudgement j;
  j.n_gamma = n.n_gamma();
  const std::vector<Vec2> group = catch_group(n, x_near);
  j.n_pi = static_cast<int>(group.size());
  if (n.d_ce() > x_near) return j;  // OutsideNear
  if (j.n_gamma <= 1) {
    j.may_catch = true;
    j.reason = CatchJudgement::Reason::Alone;
    return j;
  }
  if (j.n_pi <= 2) {
    j.reason = CatchJudgement::Reason::TooFew;
    return j;
  }
  // Every robot of Π tried as the base: O(n_π²) for this robot, over what it sees only.
  for (size_t b = 0; b < group.size(); ++b) {
    if (rear_quadrants_covered(base_angles(group, n.evader, b))) {
      j.may_catch = true;
      j.reason = CatchJudgement::Reason::Enclosed;
      j.base = static_cast<int>(b);
      return j;
    }
  }
  j.reason = CatchJudgement::Reason::NotEnclosed;
  return j;
}

}  // namespace hunt::lilcs
