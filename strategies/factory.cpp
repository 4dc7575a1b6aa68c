#include "strategies/factory.h"

#include <stdexcept>
#include <string>

#include "strategies/direction_optimizer.h"
#include "strategies/registry.h"

namespace hunt {

std::unique_ptr<Team> make_team_strategy(const WorldSpec& spec) {
  for (const auto& f : strategy_families())
    for (const auto& t : f.teams)
      if (t.info.name == spec.team.name) return t.make(spec);
  throw std::invalid_argument("unknown team strategy '" + spec.team.name + "'");
}

std::unique_ptr<EvaderStrategy> make_evader_strategy(const WorldSpec& spec) {
  for (const auto& f : strategy_families())
    for (const auto& e : f.evaders)
      if (e.info.name == spec.evader_strategy.name) return e.make(spec);
  throw std::invalid_argument("unknown evader strategy '" + spec.evader_strategy.name + "'");
}

std::unique_ptr<MotionPlanner> make_motion_planner(const WorldSpec& spec) {
  return std::make_unique<DirectionOptimizer>(PlannerParams::from(spec.team.params));
}

}  // namespace hunt
