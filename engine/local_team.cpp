// LocalTeam's controllers: one per robot id, kept sorted so summaries and copies visit them in
// a fixed order (determinism does not depend on the order robots first decided).
#include <algorithm>

#include "hunt/strategy.h"

namespace hunt {

LocalTeam::LocalTeam(const LocalTeam& other) : Team(other), copyable_(other.copyable_) {
  controllers_.reserve(other.controllers_.size());
  for (const auto& [id, c] : other.controllers_) {
    std::unique_ptr<RobotController> copy = c->clone();
    if (!copy) {
      copyable_ = false;
      controllers_.clear();
      return;
    }
    controllers_.emplace_back(id, std::move(copy));
  }
}

RobotController& LocalTeam::controller(int robot_id) {
  const auto it = std::lower_bound(controllers_.begin(), controllers_.end(), robot_id,
                                   [](const auto& e, int id) { return e.first < id; });
  if (it != controllers_.end() && it->first == robot_id) return *it->second;
  return *controllers_.emplace(it, robot_id, make_controller(robot_id))->second;
}

const RobotController* LocalTeam::find_controller(int robot_id) const {
  const auto it = std::lower_bound(controllers_.begin(), controllers_.end(), robot_id,
                                   [](const auto& e, int id) { return e.first < id; });
  return it != controllers_.end() && it->first == robot_id ? it->second.get() : nullptr;
}

std::vector<std::pair<int, const RobotController*>> LocalTeam::controllers() const {
  std::vector<std::pair<int, const RobotController*>> out;
  out.reserve(controllers_.size());
  for (const auto& [id, c] : controllers_) out.emplace_back(id, c.get());
  return out;
}

}  // namespace hunt
