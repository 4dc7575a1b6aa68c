// The bcsla family's strategies: catalog entries (names, parameters, the papers' defaults)
// and factories. The four team strategies of the BCSLA paper's Simulation 2 are one
// implementation (bcsla_team.h) with two switches.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/noise_model.h"
#include "strategies/bcsla/bcsla_team.h"
#include "strategies/direction_optimizer.h"
#include "strategies/param_fields.h"
#include "strategies/registry.h"

namespace hunt {

namespace {

// Table I (the team's own table) with the direction optimizer's two parameters before the
// extension switch, as `hunt strategies` lists them.
std::vector<ParamInfo> bcsla_params() {
  std::vector<ParamInfo> p = schema::schema_of(bcsla::BcslaParams::table());
  const auto at = p.end() - 1;  // catch_exit
  const auto& planner = PlannerParams::table();
  p.insert(at, {schema::schema_entry(planner, "zeta_rmax_deg"),
                schema::schema_entry(planner, "d_safe")});
  return p;
}

// Table I plus the engine's noise parameters (one schema, shared with LILCS).
std::vector<ParamInfo> bcsla_params_with_noise() {
  std::vector<ParamInfo> p = bcsla_params();
  for (ParamInfo& n : schema::schema_of(NoiseModel::table())) p.push_back(std::move(n));
  return p;
}

TeamEntry team(std::string name, std::string summary, bcsla::Variant v) {
  StrategyInfo info;
  info.name = std::move(name);
  info.kind = StrategyInfo::Kind::Team;
  info.summary = std::move(summary);
  info.min_robots = 3;  // the paper's N >= 3 at the start; later failures are handled
  info.params = bcsla_params_with_noise();
  return {std::move(info), [v](const WorldSpec& w) -> std::unique_ptr<Team> {
            return std::make_unique<bcsla::BcslaTeam>(w.team.params, v);
          }};
}

}  // namespace

StrategyFamily bcsla_family() {
  StrategyFamily f;
  f.teams.push_back(team("bcsla",
                         "BCSLA: dispersion search, besieging circle r_s with an adjusting "
                         "leader, shrink to r_c when the angle and distance constraints hold",
                         {true, true}));
  f.teams.push_back(team("bcslf",
                         "bcsla baseline BCSLF: BCSLA with the leader fixed at the first "
                         "detection (replaced only when it fails)",
                         {true, false}));
  f.teams.push_back(team("dsla",
                         "bcsla baseline DSLA: direct seizing, catch points at r_c from detection "
                         "on, adjusting leader",
                         {false, true}));
  f.teams.push_back(team("dslf",
                         "bcsla baseline DSLF: direct seizing with the leader fixed at the first "
                         "detection",
                         {false, false}));
  return f;
}

}  // namespace hunt
