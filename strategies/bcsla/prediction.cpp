#include "strategies/bcsla/prediction.h"

#include "strategies/bcsla/id_index.h"

namespace hunt::bcsla {

std::optional<std::size_t> reference_robot(const std::vector<RobotObs>& robots,
                                           const std::vector<int>& seen_by, const Vec2& p_T) {
  // sees[k]: robots[k]'s id is in seen_by (robot ids are unique in a view).
  std::vector<char> sees(robots.size(), 0);
  if (!seen_by.empty()) {
    const IdIndex index(robots, [](const RobotObs& r) { return r.id; });
    for (const int id : seen_by)
      if (const auto k = index.find(id)) sees[*k] = 1;
  }
  std::optional<std::size_t> best;
  double best_d = 0.0;
  for (std::size_t k = 0; k < robots.size(); ++k) {
    if (!sees[k]) continue;
    const double d = (robots[k].pose.p - p_T).norm();
    if (!best || d < best_d) {
      best = k;
      best_d = d;
    }
  }
  return best;
}

void Prediction::record(const Vec2& p_T, const Vec2& p_ref, double v_max) {
  has_ = true;
  p_rec_ = p_T;
  const Vec2 away = p_T - p_ref;
  u_ = away.norm() > 0.0 ? Vec2(away / away.norm()) : Vec2(Vec2::Zero());
  v_max_ = v_max;
}

}  // namespace hunt::bcsla
