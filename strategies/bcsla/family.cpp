// The bcsla family's strategies: catalog entries (names, parameters, the papers' defaults)
// and factories. The four team strategies of the BCSLA paper's Simulation 2 are one
// implementation (bcsla_team.h) with two switches.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/simulation.h"
#include "strategies/bcsla/bcsla_team.h"
#include "strategies/param_schema.h"
#include "strategies/registry.h"

namespace hunt {

namespace {

std::vector<ParamInfo> bcsla_params() {
  using namespace schema;
  return {
      tau_deg(),
      number("r_s", 2.0, 0.0, true, kInf, false,
             "besieging circle radius r_s (outflank; bcsla Table I: 2.0)"),
      number("r_c", 0.5, 0.0, true, kInf, false,
             "shrunk (catch) circle radius r_c (bcsla Table I: 0.5)"),
      number("k_d", 0.75, 0.0, true, kInf, false,
             "distance constraint: every robot within k_d(s_max - 3r) of its r_c point (Table I: "
             "0.75)"),
      number("k_as", 0.9, 0.0, true, 1.0, true,
             "leader selection: the current leader's d_lm is multiplied by k_as < 1 (Table I: 0.9)"),
      integer("n_prediction", 20, 0, 1e9,
              "N_prediction: steps the team predicts the lost evader before searching again "
              "(Table I: 20)"),
      zeta_rmax_deg(),
      d_safe(),
      boolean("catch_exit", false,
              "not from the paper: leave catch for prediction when the evader is "
              "lost; 0 = the paper's model, catch lasts until capture"),
  };
}

// Table I plus the engine's noise parameters (one schema, shared with LILCS).
std::vector<ParamInfo> bcsla_params_with_noise() {
  std::vector<ParamInfo> p = bcsla_params();
  for (ParamInfo& n : noise_param_schema()) p.push_back(std::move(n));
  return p;
}

TeamEntry team(std::string name, std::string summary, bcsla::Variant v) {
  StrategyInfo info;
  info.name = std::move(name);
  info.kind = StrategyInfo::Kind::Team;
  info.summary = std::move(summary);
  info.min_robots = 3;  // the paper's N >= 3 at the start; later failures are handled
  info.params = bcsla_params_with_noise();
  return {std::move(info), [v](const WorldSpec& w) -> std::unique_ptr<TeamStrategy> {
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
