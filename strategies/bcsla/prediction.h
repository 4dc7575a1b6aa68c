// The predict strategy of state q4 (bcsla §4.5): while the evader is
// seen the team records its position P_T^rec and the position P_ref of a reference robot;
// once it is lost the evader is supposed to flee directly away from the reference robot at
// the robot's maximum step.
// Labels such as (A6) are the decisions listed in docs/decisions.md.
#pragma once

#include <optional>
#include <vector>

#include "hunt/observation.h"

namespace hunt::bcsla {

// A6: the reference robot is the nearest normal robot that sees the evader (ties: the
// first in `robots`, i.e. world-file order). Index into `robots`; none if nobody sees it.
// O(N + |seen_by|): the seen ids are marked through one id index, not searched per robot.
std::optional<std::size_t> reference_robot(const std::vector<RobotObs>& robots,
                                           const std::vector<int>& seen_by, const Vec2& p_T);

class Prediction {
 public:
  // Records one sighting: P_T^rec, P_ref and the reference robot's maximum step v_max.
  void record(const Vec2& p_T, const Vec2& p_ref, double v_max);
  bool has_record() const { return has_; }
  // u = (P_T^rec − P_ref)/|P_T^rec − P_ref| (zero if they coincide).
  const Vec2& direction() const { return u_; }
  const Vec2& recorded() const { return p_rec_; }
  // A6: P̂_T(k) = P_T^rec + k·v_max·u, the supposed position at the k-th step of q4.
  Vec2 supposed(int k) const { return p_rec_ + (static_cast<double>(k) * v_max_) * u_; }

 private:
  bool has_ = false;
  Vec2 p_rec_ = Vec2::Zero();
  Vec2 u_ = Vec2::Zero();
  double v_max_ = 0.0;
};

}  // namespace hunt::bcsla
