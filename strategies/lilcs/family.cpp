// The lilcs family's strategies: catalog entries (names, parameters, the papers' defaults)
// and factories. The LILCS paper's Table I is missing from the OCR; the defaults are the values
// docs/lilcs.md gives, inside the ranges the paper's text states.
#include <memory>
#include <utility>
#include <vector>

#include "engine/noise_model.h"
#include "strategies/direction_optimizer.h"
#include "strategies/lilcs/lilcs_team.h"
#include "strategies/param_fields.h"
#include "strategies/registry.h"

namespace hunt {

namespace {

std::vector<ParamInfo> lilcs_params() {
  using namespace schema;
  std::vector<ParamInfo> p = schema_of(lilcs::LilcsParams::table());
  for (ParamInfo& q : schema_of(PlannerParams::table())) p.push_back(std::move(q));
  for (ParamInfo& n : schema_of(NoiseModel::table())) p.push_back(std::move(n));
  return p;
}

}  // namespace

StrategyFamily lilcs_family() {
  StrategyFamily f;
  StrategyInfo info;
  info.name = "lilcs";
  info.kind = StrategyInfo::Kind::Team;
  info.summary =
      "LILCS: every robot decides alone in its own local frame, no communication; "
      "search / pursue (zones, cooperation angle) / catch / predict";
  info.min_robots = 1;  // Simulation 2 ends with two working robots
  info.params = lilcs_params();
  f.teams.push_back({std::move(info), [](const WorldSpec& w) -> std::unique_ptr<Team> {
                       return std::make_unique<lilcs::LilcsTeam>(w.team.params);
                     }});
  return f;
}

}  // namespace hunt
