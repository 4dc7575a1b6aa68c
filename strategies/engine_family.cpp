// The engine's own strategies: the greedy baseline team and the hunting evaders.
#include "strategies/direction_optimizer.h"
#include "strategies/greedy.h"
#include "strategies/param_fields.h"
#include "strategies/registry.h"
#include "strategies/safety_motion.h"

namespace hunt {

namespace {

StrategyInfo evader_info(std::string name, std::string summary, std::vector<ParamInfo> params) {
  StrategyInfo s;
  s.name = std::move(name);
  s.kind = StrategyInfo::Kind::Evader;
  s.summary = std::move(summary);
  s.params = std::move(params);
  return s;
}

template <class Impl>
EvaderEntry evader(StrategyInfo info) {
  return {std::move(info), [](const WorldSpec& w) -> std::unique_ptr<EvaderStrategy> {
            return std::make_unique<Impl>(w.evader_strategy.params);
          }};
}

}  // namespace

StrategyFamily engine_family() {
  using namespace schema;
  StrategyFamily f;

  StrategyInfo greedy;
  greedy.name = "greedy";
  greedy.kind = StrategyInfo::Kind::Team;
  greedy.summary =
      "baseline: every robot heads straight for the evader once seen, random search (eq. 1) before";
  greedy.min_robots = 1;
  greedy.params = schema_of(GreedyParams::table());
  for (ParamInfo& p : schema_of(PlannerParams::table())) greedy.params.push_back(std::move(p));
  f.teams.push_back({std::move(greedy), [](const WorldSpec& w) -> std::unique_ptr<Team> {
                       return std::make_unique<GreedyTeam>(w.team.params);
                     }});

  f.evaders.push_back(evader<SafetyMotionEvader>(evader_info(
      "safety-motion",
      "bcsla safety-motion: flee along the front candidate with the most clearance (eqs 9-11)",
      schema_of(SafetyParams::table()))));
  f.evaders.push_back(evader<RandomEvader>(evader_info(
      "random", "random +-tau turn and a full step each tick when it keeps L_safe, else turn right",
      schema_of(SafetyParams::table()))));
  f.evaders.push_back(
      evader<StaticEvader>(evader_info("static", "never moves (capture is still tested by eq. 10)",
                                       schema_of(CaptureParams::table()))));
  return f;
}

}  // namespace hunt
