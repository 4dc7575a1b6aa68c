#include "strategies/factory.h"

#include <stdexcept>
#include <string>

#include "strategies/direction_optimizer.h"
#include "strategies/registry.h"

namespace hunt {

namespace {
double param_or(const Params& p, const char* key, double fallback) {
  const auto it = p.find(key);
  return it == p.end() ? fallback : it->second;
}
}  // namespace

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
  const double d_safe = param_or(spec.team.params, "d_safe", kDefaultDSafe);
  const double zeta_rmax =
      deg2rad(param_or(spec.team.params, "zeta_rmax_deg", kDefaultZetaRmaxDeg));
  return std::make_unique<DirectionOptimizer>(d_safe, zeta_rmax);
}

}  // namespace hunt
