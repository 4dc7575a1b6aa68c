// The lilcs family's strategies: catalog entries (names, parameters, the papers' defaults)
// and factories. The LILCS paper's Table I is missing from the OCR; the defaults are the values
// docs/lilcs.md gives, inside the ranges the paper's text states.
#include <memory>
#include <utility>
#include <vector>

#include "core/simulation.h"
#include "strategies/lilcs/lilcs_team.h"
#include "strategies/param_schema.h"
#include "strategies/registry.h"

namespace hunt {

namespace {

std::vector<ParamInfo> lilcs_params() {
  using namespace schema;
  std::vector<ParamInfo> p = {
      number("alpha_s_deg", 10.0, 0.0, true, 45.0, false,
             "search turn angle alpha_s, degrees, in (0, 45] (sec. II-A; proposed 10 = BCSLA tau)"),
      number("k1", 6.25, 0.0, false, kInf, false,
             "x_far = S_max - k1 r, x_far in (S/2, 2S/3) => k1 in (5, 7.5) (proposed 6.25: x_far "
             "1.75)"),
      number("k2", 8.75, 0.0, false, kInf, false,
             "x_near = S_max - k2 r, x_near in (S/3, S/2) => k2 in (7.5, 10) (proposed 8.75: "
             "x_near 1.25)"),
      number("delta", 0.1, 0.0, false, kInf, false,
             "margin Delta: pursue waits at x_near - 2 Delta inside x_far (proposed 0.1)"),
      number("k3", 2.5, 0.0, true, kInf, false,
             "catch radius r_c = k3 r < x_near - 2 Delta (proposed 2.5: r_c 0.5)"),
      integer("step_catch", 10, 1, 1e9,
              "ticks a catch decision lasts without re-judging the catch condition (proposed 10)"),
      integer("step_predict", 20, 0, 1e9,
              "prediction horizon: ticks of predict before searching again (proposed 20)"),
      d_safe(),
      zeta_rmax_deg(),
  };
  for (ParamInfo& n : noise_param_schema()) p.push_back(std::move(n));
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
  f.teams.push_back({std::move(info), [](const WorldSpec& w) -> std::unique_ptr<TeamStrategy> {
                       return std::make_unique<lilcs::LilcsTeam>(w.team.params);
                     }});
  return f;
}

}  // namespace hunt
