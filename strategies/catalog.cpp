#include "strategies/catalog.h"

#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace hunt {

namespace {

using T = ParamInfo::Type;

ParamInfo number(std::string name, double def, double lo, bool lo_open, double hi, bool hi_open,
                 std::string help) {
  ParamInfo p;
  p.name = std::move(name);
  p.default_value = def;
  p.type = T::Number;
  p.lo = lo;
  p.lo_open = lo_open;
  p.hi = hi;
  p.hi_open = hi_open;
  p.help = std::move(help);
  return p;
}

constexpr double kInf = std::numeric_limits<double>::infinity();

ParamInfo tau_deg() {
  return number("tau_deg", 10.0, 0.0, false, 180.0, false,
                "random rotation angle of the search step, degrees (eq. 1; seed 000 Table I: 10)");
}

ParamInfo q_param() {
  ParamInfo p;
  p.name = "Q";
  p.default_value = 24;
  p.type = T::Integer;
  p.lo = 4;
  p.multiple_of = 4;
  p.help = "number of candidate escape directions, a multiple of 4 (eq. 9; seed 000 Table I: 24)";
  return p;
}

ParamInfo l_safe() {
  return number("L_safe", 0.39, 0.0, true, kInf, false,
                "evader safety distance to every sensed border (eq. 10; seed 000 Table I: 0.39)");
}

StrategyInfo evader(std::string name, std::string summary, std::vector<ParamInfo> params) {
  StrategyInfo s;
  s.name = std::move(name);
  s.kind = StrategyInfo::Kind::Evader;
  s.summary = std::move(summary);
  s.params = std::move(params);
  return s;
}

StrategyCatalog build() {
  StrategyCatalog c;

  StrategyInfo greedy;
  greedy.name = "greedy";
  greedy.kind = StrategyInfo::Kind::Team;
  greedy.summary =
      "baseline: every robot heads straight for the evader once seen, random search (eq. 1) before";
  greedy.min_robots = 1;
  greedy.params = {
      tau_deg(),
      number("d_safe", 0.3, 0.0, true, kInf, false,
             "direction-optimization safety distance D_safe (eq. 2; seed 000 Table I: 0.3)"),
      number("zeta_rmax_deg", 90.0, 0.0, true, 180.0, false,
             "maximum turn per step, degrees (eq. 6; seed 000 Table I: 90)"),
  };
  c.strategies.push_back(std::move(greedy));

  c.strategies.push_back(evader(
      "safety-motion",
      "seed 000 safety-motion: flee along the front candidate with the most clearance (eqs 9-11)",
      {q_param(), l_safe(), tau_deg()}));
  c.strategies.push_back(evader(
      "random", "random +-tau turn and a full step each tick when it keeps L_safe, else turn right",
      {q_param(), l_safe(), tau_deg()}));
  c.strategies.push_back(evader("static", "never moves (capture is still tested by eq. 10)",
                                {q_param(), l_safe()}));
  return c;
}

}  // namespace

const StrategyCatalog& strategy_catalog() {
  static const StrategyCatalog catalog = build();
  return catalog;
}

}  // namespace hunt
