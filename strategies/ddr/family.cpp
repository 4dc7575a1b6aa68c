// The ddr family's strategies: catalog entries (names, parameters, the papers'
// defaults) and factories. ddr-bounded drives exactly one differential-drive robot; the
// evaders are omnidirectional. Capture does not apply to any of them.
#include "engine/key_path.h"
#include "engine/number_format.h"
#include "strategies/ddr/bounded.h"
#include "strategies/ddr/evaders.h"
#include "strategies/param_schema.h"
#include "strategies/registry.h"

namespace hunt {

namespace {

// ddr-bounded holds its distance to the evader in the band [L_goal - epsilon, L_goal + epsilon]:
// its robot must sense the evader anywhere in the band, or it loses sight of it there.
std::vector<Problem> goal_band_in_range(const WorldSpec& w) {
  const ddr::BoundedParams p = ddr::BoundedParams::from(w.team.params);
  const double outer = p.L_goal + p.epsilon;
  std::vector<Problem> out;
  for (size_t i = 0; i < w.robots.size(); ++i) {
    const AgentSpec& a = w.robots[i];
    if (!(outer > a.sensing_range)) continue;
    Problem problem;
    problem.key = "team.params.L_goal";
    problem.text = "the goal band's outer edge L_goal + epsilon = " + fmt_general(p.L_goal) +
                   " + " + fmt_general(p.epsilon) + " = " + fmt_general(outer) +
                   " is beyond robot " + std::to_string(a.id) + "'s sensing_range " +
                   fmt_general(a.sensing_range) +
                   ": it could not see the evader there (raise sensing_range or lower L_goal)";
    problem.also = {"team.params.epsilon",
                    key_path_join(key_path_index("robots", i), "sensing_range")};
    out.push_back(std::move(problem));
  }
  return out;
}

StrategyInfo evader_info(std::string name, std::string summary, std::vector<ParamInfo> params) {
  StrategyInfo s;
  s.name = std::move(name);
  s.kind = StrategyInfo::Kind::Evader;
  s.summary = std::move(summary);
  s.capture_applies = false;
  s.kinematics = {Kinematics::Omni};
  s.params = std::move(params);
  return s;
}

}  // namespace

StrategyFamily ddr_family() {
  using namespace schema;
  StrategyFamily f;

  StrategyInfo team;
  team.name = "ddr-bounded";
  team.kind = StrategyInfo::Kind::Team;
  team.summary =
      "ddr Theorem 1: align at constant L (u3*, eq. 16), then sub-motions of T-hat "
      "(eq. 36) toward/away from the evader until |L - L_goal| <= stop_tolerance";
  team.min_robots = 1;
  team.max_robots = 1;
  team.capture_applies = false;
  team.kinematics = {Kinematics::Differential};
  team.params = schema_of(ddr::BoundedParams::table());
  team.check = goal_band_in_range;
  f.teams.push_back({std::move(team), [](const WorldSpec& w) -> std::unique_ptr<Team> {
                       return std::make_unique<ddr::BoundedTeam>(w.team.params);
                     }});

  f.evaders.push_back(
      {evader_info("ddr-optimal",
                   "ddr evader: full speed along u2* (eq. 19) while the DDR aligns, "
                   "radial while it moves (the paper's simulations)",
                   schema_of(ddr::OptimalParams::table())),
       [](const WorldSpec& w) -> std::unique_ptr<EvaderStrategy> {
         return std::make_unique<ddr::OptimalEvader>(w.evader_strategy.params,
                                                     ddr::evader_L_goal(w));
       }});

  f.evaders.push_back(
      {evader_info("ddr-adversary",
                   "full speed along whichever of `directions` headings leaves the largest "
                   "M(L, delta) after the tick; ties: the larger |L - L_goal|",
                   schema_of(ddr::AdversaryParams::table())),
       [](const WorldSpec& w) -> std::unique_ptr<EvaderStrategy> {
         return std::make_unique<ddr::AdversaryEvader>(w.evader_strategy.params,
                                                       ddr::evader_L_goal(w));
       }});

  f.evaders.push_back({evader_info("ddr-random",
                                   "omnidirectional random walk: a uniform direction held for an "
                                   "exponential time of mean mean_hold seconds",
                                   schema_of(ddr::RandomOmniParams::table())),
                       [](const WorldSpec& w) -> std::unique_ptr<EvaderStrategy> {
                         return std::make_unique<ddr::RandomOmniEvader>(w.evader_strategy.params);
                       }});
  return f;
}

}  // namespace hunt
