#include "strategies/factory.h"

#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "strategies/direction_optimizer.h"
#include "strategies/greedy.h"
#include "strategies/safety_motion.h"

namespace hunt {

namespace {

template <class Base>
using Maker = std::function<std::unique_ptr<Base>(const Params&)>;

template <class Base>
struct Row {
  const char* name;
  Maker<Base> make;
};

template <class Base, class Impl>
Row<Base> row(const char* name) {
  return {name, [](const Params& p) -> std::unique_ptr<Base> { return std::make_unique<Impl>(p); }};
}

const std::vector<Row<TeamStrategy>>& team_table() {
  static const std::vector<Row<TeamStrategy>> t{
      row<TeamStrategy, GreedyTeam>("greedy"),
  };
  return t;
}

const std::vector<Row<EvaderStrategy>>& evader_table() {
  static const std::vector<Row<EvaderStrategy>> t{
      row<EvaderStrategy, SafetyMotionEvader>("safety-motion"),
      row<EvaderStrategy, RandomEvader>("random"),
      row<EvaderStrategy, StaticEvader>("static"),
  };
  return t;
}

template <class Base>
std::unique_ptr<Base> make(const std::vector<Row<Base>>& table, const StrategySpec& s,
                           const char* kind) {
  for (const auto& r : table)
    if (s.name == r.name) return r.make(s.params);
  throw std::invalid_argument(std::string("unknown ") + kind + " strategy '" + s.name + "'");
}

double param_or(const Params& p, const char* key, double fallback) {
  const auto it = p.find(key);
  return it == p.end() ? fallback : it->second;
}

}  // namespace

std::unique_ptr<TeamStrategy> make_team_strategy(const WorldSpec& spec) {
  return make(team_table(), spec.team, "team");
}

std::unique_ptr<EvaderStrategy> make_evader_strategy(const WorldSpec& spec) {
  return make(evader_table(), spec.evader_strategy, "evader");
}

std::unique_ptr<MotionPlanner> make_motion_planner(const WorldSpec& spec) {
  const double d_safe = param_or(spec.team.params, "d_safe", kDefaultDSafe);
  const double zeta_rmax = deg2rad(param_or(spec.team.params, "zeta_rmax_deg", rad2deg(kDefaultZetaRmax)));
  return std::make_unique<DirectionOptimizer>(d_safe, zeta_rmax);
}

}  // namespace hunt
